#pragma once
// The sampling a frame uses, shared by the GL renderer and the CPU reference so both sample the
// same points: view-aligned planes at eye depths d_k = dmin + (k + 0.5) * step, k = 0..K-1,
// covering the volume box's depth range, and one ray per pixel centre.
//
// Conventions (both implementations follow them; see also render/core/src/CpuReference.cpp):
// - World units are mm (patient LPS axes); the volume box is centred at the origin and turned by
//   the volume's display axes; voxel i's centre at texture coordinate (i + 0.5) / dim
//   (GL_CLAMP_TO_EDGE, GL_LINEAR). Gradients are taken along the index axes and turned into world
//   space by the same axes.
// - Pixel (x, y) has its centre at (x + 0.5, y + 0.5) with y = 0 the bottom row (GL order).
// - Orthographic rays start on the plane z_eye = 0 and run along -z; perspective rays start at
//   the eye. A sample on plane k lies where the ray's depth -z_eye equals d_k, so the ray length
//   between two planes is step / c with c = -dir.z (the per-pixel opacity correction uses it).
// - The opacity correction's reference length is one voxel of the smallest spacing.
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "halo/Halo.h"
#include "halo/PipelineConstants.h"

namespace halo {

class Volume;
struct Scene;

/// A frame may be one tile of a larger image: the pixels [x, x + width) x [y, y + height) of a
/// fullWidth x fullHeight image (bottom-up). Rays, the halo field's grid and reach and the cut
/// fade are those of the full image, so tiles put together equal the untiled frame (TiledRender.h).
/// fullWidth 0: the frame is the whole image.
struct FrameWindow {
    int fullWidth = 0, fullHeight = 0;
    int x = 0, y = 0;
    bool whole() const { return fullWidth <= 0; }
};

struct FrameSetup {
    int width = 0, height = 0;
    int fullWidth = 0, fullHeight = 0;  ///< the image this frame is a window of (= width, height untiled)
    int offsetX = 0, offsetY = 0;       ///< the frame's pixel (0, 0) in that image
    bool perspective = false;
    glm::dmat4 view{1.0};      ///< world -> eye
    glm::dmat4 eyeToTex{1.0};  ///< eye -> volume texture coordinates
    double tanHalfFovY = 0, aspect = 1, orthoHalfHeight = 1;
    double dmin = 0;           ///< depth of the front of slice 0's slab
    double step = 1;           ///< distance between planes, mm
    int sliceCount = 0;        ///< K
    double unitLength = 1;     ///< the voxel unit in mm
    glm::dvec3 extent{1};      ///< volume box, mm
    glm::ivec3 dims{1};
    /// The part of the box (texture coordinates) rays are clipped to: all of it by default; the
    /// GL renderer narrows it to the bricks a frame can see or seed (empty-space skipping).
    glm::dvec3 clipLo{0.0}, clipHi{1.0};
    /// The scene's enabled clip planes in eye space: a point p is kept where dot(xyz, p) <= w.
    std::vector<glm::dvec4> planesEye;
    /// Columns: world directions of the volume's index axes (Volume::displayAxes()).
    glm::dmat3 axes{1.0};

    /// Eye-space origin and unit direction of the ray through the centre of pixel (x, y).
    void ray(int x, int y, glm::dvec3& origin, glm::dvec3& dir) const;
    /// The same through a position (px, py) of the whole frame, 0..fullWidth x 0..fullHeight
    /// (bottom-up; a pixel's centre at +0.5): for picking at a sub-pixel position.
    void rayAt(double px, double py, glm::dvec3& origin, glm::dvec3& dir) const;
    /// Slice index range [kFirst, kLast] of the planes the ray meets inside the box; false if none.
    bool sliceRange(const glm::dvec3& origin, const glm::dvec3& dir, int& kFirst, int& kLast) const;
    /// The ray's parameter interval [t0, t1] (origin + t dir) inside the box and the clip planes;
    /// false if it misses them.
    bool rayInterval(const glm::dvec3& origin, const glm::dvec3& dir, double& t0, double& t1) const;
    /// The planes [kFirst, kLast] whose samples lie in [t0, t1] of a ray with direction `dir`
    /// from `origin`; false if none.
    bool slicesOf(const glm::dvec3& origin, const glm::dvec3& dir, double t0, double t1, int& kFirst, int& kLast) const;
};

/// Where the halo field lives: one field pixel spans f = scaleQ64 / 64 frame pixels (f >= 1,
/// in steps of 1/64 so that GL and the CPU map pixels with the same integer arithmetic).
struct HaloFieldLayout {
    int scaleQ64 = 64;
    int width = 0, height = 0;  ///< field size
    int passes = 0;             ///< spreading passes at the field's resolution
    /// Below the reference size, pass i's taps lie stepScale x 2^(passes - i) pixels apart, read
    /// linearly between pixels (in (0.5, 1]; 1 at and above the reference size): halo widths
    /// follow the frame's size continuously instead of in powers of two.
    double stepScale = 1.0;
    double scale() const { return scaleQ64 / 64.0; }
    /// Whether the field's pixels are not the frame's (scaleQ64 != 64).
    bool scaled() const { return scaleQ64 != 64; }
    /// Spreading pass i's (1..passes) tap distance in field pixels: stepScale x 2^(passes - i).
    double step(int pass) const { return stepScale * std::exp2(std::max(0, passes - pass)); }
};

/// One axis of spreading pass i (1..passes): the (1 2 1)/4 Gaussian's taps at -s, 0, s, s =
/// stepScale x 2^(passes - i), each read linearly between the two pixels around it, as integer
/// offsets and weights (3 taps where s is a whole number or below 1, else 5). The pass's 3x3
/// kernel is the outer product of this with itself; outside the image reads 0.
struct SpreadTaps {
    int count = 3;
    int offset[5] = {};
    double weight[5] = {};
};
SpreadTaps spreadTaps(const HaloFieldLayout& layout, int pass);
/// The field layout for a w x h frame: the reference size and half resolution of `s`. For a
/// window of a larger image the scale and passes are the full image's; the window's offset must
/// be a multiple of fieldAlignment() so its field pixels are the full field's.
HaloFieldLayout haloFieldLayout(const HaloSharedSettings& s, int width, int height, const FrameWindow& window = {});
/// Frame pixels a window's offset must be a multiple of for a field of scale scaleQ64 / 64.
int fieldAlignment(int scaleQ64);
/// The field pixel holding frame pixel x (the one whose span contains the pixel's centre): the
/// field's size (the last frame pixel's), and the field pixel a frame pixel mostly lies in.
inline int fieldPixelOf(int x, int scaleQ64) { return ((2 * x + 1) * 32) / scaleQ64; }

// A reduced field's seeds are the exact box filter of the frame's: field pixel f spans frame
// positions [f k/64, (f + 1) k/64) (k = scaleQ64), and frame pixel x, spanning [x, x + 1),
// weighs with its overlap, so a pixel straddling two field pixels counts in both. The weights'
// centroid is the field pixel's centre, where the field is read back (the mean of the pixels
// whose centres fall in f sat 1/4 frame pixel off at k = 96: issue 35). Integer arithmetic in
// 1/64 frame pixels, the same in halo_gradient.frag (GL) and CpuFrame::reduceSeeds.
/// The first and last frame pixels overlapping field pixel f (the last may lie past the frame).
inline int firstFramePixelOf(int f, int scaleQ64) { return (f * scaleQ64) / 64; }
inline int lastFramePixelOf(int f, int scaleQ64) { return ((f + 1) * scaleQ64 - 1) / 64; }
/// The first and last field pixels frame pixel x overlaps (equal, or neighbours).
inline int firstFieldPixelOf(int x, int scaleQ64) { return (64 * x) / scaleQ64; }
inline int lastFieldPixelOf(int x, int scaleQ64) { return (64 * x + 63) / scaleQ64; }
/// The overlap of frame pixel x with field pixel f in 1/64 frame pixels (0 to 64; a field pixel's
/// overlaps sum to scaleQ64 where it lies inside the frame).
inline int fieldOverlapQ64(int x, int f, int scaleQ64) {
    return std::max(0, std::min(64 * x + 64, (f + 1) * scaleQ64) - std::max(64 * x, f * scaleQ64));
}

/// Throws RenderError if the viewport is empty or the camera is degenerate.
FrameSetup makeFrameSetup(const Scene& scene, const Volume& volume, int width, int height,
                          const FrameWindow& window = {});

/// Seeding guards shared by both implementations: x^e for x >= 0 computed as
/// exp2(clamp(e * log2(max(x, kPowMinBase)), kPowMinExponent, kPowMaxExponent)), so 0^0 = 1,
/// 0^e = 0, and no overflow.
double guardedPow(double x, double e);


} // namespace halo
