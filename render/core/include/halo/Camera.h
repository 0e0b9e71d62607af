#pragma once
// Orbit camera around a target in the volume's box (world units are millimetres, the volume box
// centred at the origin).
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace halo {

enum class Projection { Orthographic, Perspective };

/// The six standard views, named by where the viewer stands relative to the patient's axes of
/// the volume (x: patient left, y: posterior, z: superior when the direction matrix is identity
/// in LPS).
enum class StandardView { Anterior, Posterior, Left, Right, Superior, Inferior };

struct Camera {
    Projection projection = Projection::Orthographic;
    glm::dvec3 target{0, 0, 0};
    /// Rotation from camera space (looking along -z, +y up) to world space.
    glm::dquat rotation{1, 0, 0, 0};
    /// Distance from eye to target (perspective); for orthographic it only places the eye.
    double distance = 500;
    /// Field of view in degrees across the image's shorter side (perspective): the height of a
    /// landscape image, the width of a portrait one, so what is framed stays framed at any aspect.
    double fovYDeg = 30;
    /// Visible extent in mm across the image's shorter side (orthographic).
    double orthoHeight = 300;

    glm::dvec3 eye() const;
    glm::dmat4 view() const;                 ///< world -> eye
    glm::dmat4 projectionMatrix(double aspect, double zNear, double zFar) const;

    void orbit(double dxDeg, double dyDeg);  ///< about the target, screen axes
    void pan(double dxMm, double dyMm);      ///< in the image plane
    void zoom(double factor);                ///< > 1 zooms in
    /// Frames the bounding sphere of a box of the given extent (centred at the origin, its axes
    /// turned by `boxAxes`, e.g. a volume's direction matrix), with a small margin, about its
    /// centre: the box fits at every aspect and stays in the picture however the camera orbits.
    void fit(glm::dvec3 extent, const glm::dmat3& boxAxes = glm::dmat3(1.0));
    /// The same for the part lo..hi of such a box (index-aligned mm, box centred at the origin):
    /// the target moves to its centre.
    void fitBox(glm::dvec3 lo, glm::dvec3 hi, const glm::dmat3& boxAxes = glm::dmat3(1.0));
    /// Frames the box as seen from the current direction, tightly (its projected size, a 4%
    /// margin), for the given aspect; an orbit may cut it off. Tests use it to fill small images.
    void fitTight(glm::dvec3 extent, double aspect = 1.0, const glm::dmat3& boxAxes = glm::dmat3(1.0));
    void setStandardView(StandardView v, glm::dvec3 extent, const glm::dmat3& boxAxes = glm::dmat3(1.0));
    bool operator==(const Camera&) const = default;
};

const char* standardViewName(StandardView v);
/// Parses "anterior", "posterior", "left", "right", "superior", "inferior"; false if unknown.
bool parseStandardView(const std::string& name, StandardView& out);

} // namespace halo
