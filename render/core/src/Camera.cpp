#include "halo/Camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace halo {

glm::dvec3 Camera::eye() const { return target + rotation * glm::dvec3(0, 0, distance); }

glm::dmat4 Camera::view() const {
    const glm::dmat3 r = glm::mat3_cast(rotation);  // camera -> world
    glm::dmat4 v(glm::transpose(r));
    const glm::dvec3 e = eye();
    v[3] = glm::dvec4(-(glm::transpose(r) * e), 1.0);
    return v;
}

glm::dmat4 Camera::projectionMatrix(double aspect, double zNear, double zFar) const {
    // fovYDeg and orthoHeight span the shorter side: a portrait image widens its vertical span.
    const double a = std::max(aspect, 1e-9), tall = a < 1.0 ? 1.0 / a : 1.0;
    if (projection == Projection::Perspective)
        return glm::perspective(2.0 * std::atan(std::tan(glm::radians(fovYDeg) * 0.5) * tall), a, zNear, zFar);
    const double h = orthoHeight * 0.5 * tall, w = h * a;
    return glm::ortho(-w, w, -h, h, zNear, zFar);
}

void Camera::orbit(double dxDeg, double dyDeg) {
    // Turn about the camera's own up and right axes, so dragging feels the same in every pose.
    const glm::dvec3 up = rotation * glm::dvec3(0, 1, 0);
    const glm::dvec3 right = rotation * glm::dvec3(1, 0, 0);
    const glm::dquat qx = glm::angleAxis(glm::radians(-dxDeg), up);
    const glm::dquat qy = glm::angleAxis(glm::radians(-dyDeg), right);
    rotation = glm::normalize(qy * qx * rotation);
}

void Camera::pan(double dxMm, double dyMm) {
    target += rotation * glm::dvec3(-dxMm, -dyMm, 0);
}

void Camera::zoom(double factor) {
    if (!(factor > 0) || !std::isfinite(factor)) return;
    if (projection == Projection::Perspective) distance = std::max(1e-3, distance / factor);
    else orthoHeight = std::max(1e-3, orthoHeight / factor);
}

void Camera::fit(glm::dvec3 extent, const glm::dmat3& boxAxes) { fitBox(-0.5 * extent, 0.5 * extent, boxAxes); }

void Camera::fitBox(glm::dvec3 lo, glm::dvec3 hi, const glm::dmat3& boxAxes) {
    // The bounding sphere: the framing does not depend on the view direction, so orbiting never
    // cuts the framed content off; the shorter image side spans its diameter plus a margin.
    const double margin = 1.02;
    const double r = std::max(0.5 * glm::length(hi - lo), 1e-3) * margin;
    target = boxAxes * (0.5 * (lo + hi));
    orthoHeight = 2.0 * r;
    const double t = std::tan(glm::radians(fovYDeg) * 0.5);
    // Perspective: the sphere seen from the eye fills the field of view (sin, not tan).
    distance = r / std::sin(std::atan(t));
    if (projection == Projection::Orthographic) distance = std::max(distance, 2.0 * r + 1.0);
}

void Camera::fitTight(glm::dvec3 extent, double aspect, const glm::dmat3& boxAxes) {
    // Frame the box as seen from the current direction: its projected half-width and
    // half-height, with a small margin, so figures are filled whatever the orientation.
    const double a = std::max(aspect, 1e-6);
    const glm::dmat3 toCam = glm::transpose(glm::mat3_cast(rotation));
    double hx = 0, hy = 0, hz = 0;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 p((c & 1 ? 0.5 : -0.5) * extent.x, (c & 2 ? 0.5 : -0.5) * extent.y,
                           (c & 4 ? 0.5 : -0.5) * extent.z);
        const glm::dvec3 q = toCam * (boxAxes * p);
        hx = std::max(hx, std::fabs(q.x));
        hy = std::max(hy, std::fabs(q.y));
        hz = std::max(hz, std::fabs(q.z));
    }
    const double margin = 1.04;
    // orthoHeight spans the shorter side: the height of a landscape image, the width of a portrait one.
    const double halfH = (a >= 1.0 ? std::max(hy, hx / a) : std::max(hx, hy * a)) * margin;
    orthoHeight = 2.0 * halfH;
    const double t = std::tan(glm::radians(fovYDeg) * 0.5);
    // The nearest face of the box must fit too: distance to it plus the half-depth.
    distance = halfH / t + hz;
    if (projection == Projection::Orthographic) distance = std::max(distance, 2.0 * hz + 1.0);
    target = glm::dvec3(0);
}

void Camera::setStandardView(StandardView v, glm::dvec3 extent, const glm::dmat3& boxAxes) {
    // World axes follow the volume's index axes: x (left), y (posterior), z (superior) for LPS
    // data. Camera looks along -z_cam; we choose where the eye sits and which way is up.
    glm::dvec3 back, up;  // back: from target towards the eye
    switch (v) {
    case StandardView::Anterior: back = {0, -1, 0}; up = {0, 0, 1}; break;
    case StandardView::Posterior: back = {0, 1, 0}; up = {0, 0, 1}; break;
    case StandardView::Left: back = {1, 0, 0}; up = {0, 0, 1}; break;
    case StandardView::Right: back = {-1, 0, 0}; up = {0, 0, 1}; break;
    case StandardView::Superior: back = {0, 0, 1}; up = {0, -1, 0}; break;
    case StandardView::Inferior: back = {0, 0, -1}; up = {0, -1, 0}; break;
    }
    const glm::dvec3 right = glm::cross(up, back);
    glm::dmat3 m(right, up, back);  // columns: camera x, y, z in world
    rotation = glm::normalize(glm::quat_cast(m));
    fit(extent, boxAxes);
}

const char* standardViewName(StandardView v) {
    switch (v) {
    case StandardView::Anterior: return "anterior";
    case StandardView::Posterior: return "posterior";
    case StandardView::Left: return "left";
    case StandardView::Right: return "right";
    case StandardView::Superior: return "superior";
    case StandardView::Inferior: return "inferior";
    }
    return "?";
}

bool parseStandardView(const std::string& name, StandardView& out) {
    for (auto v : {StandardView::Anterior, StandardView::Posterior, StandardView::Left,
                   StandardView::Right, StandardView::Superior, StandardView::Inferior})
        if (name == standardViewName(v)) { out = v; return true; }
    return false;
}

} // namespace halo
