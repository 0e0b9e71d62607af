// The slab pass's frame (slab.frag): the textures and uniforms every variant reads, the pixel's
// ray, and the volume's value and gradient between voxels. A feature's own uniforms are declared
// in its file.
#define ACTIVE_MASK (OCC_MASK | EMI_MASK)
#define SMALLEST_NORMAL 1.17549435e-38
#define LOG2_POW_MIN_BASE (log2(POW_MIN_BASE))

layout(binding = UNIT_VOLUME) uniform sampler3D uVolume;   // normalised value, R16
layout(binding = UNIT_TF) uniform sampler1D uTF;           // straight RGBA, TF_SIZE entries
layout(binding = UNIT_COLOR) uniform sampler2D uColorIn;   // premultiplied colour so far
layout(binding = UNIT_SLICE_RANGE) uniform isampler2D uSliceRange;  // first and last plane index per pixel
layout(binding = UNIT_GRADIENT) uniform sampler3D uGradient;        // per-voxel central differences (GRADIENT_TEXTURE)

uniform mat4 uEyeToTex;
uniform mat4 uEyeToWorld;
uniform mat3 uAxes;        // world directions of the index axes
uniform vec2 uViewport;      // the full image (a tile is a window of it)
uniform vec2 uWindowOffset;  // this frame's pixel (0, 0) in the full image
uniform float uTanHalfFov;
uniform float uAspect;
uniform float uOrthoHalfHeight;
uniform float uDmin;
uniform float uStep;
uniform float uUnit;
uniform int uKBegin;
uniform int uKEnd;
uniform vec3 uTexStep;     // one voxel in texture coordinates
uniform vec3 uVolumeDims;
uniform vec3 uGradAxis;    // unit / (2 * spacing): central differences per voxel unit
uniform float uTermination;
uniform float uColorTermination;  // FramePlan::colorTermination (at most uTermination)
uniform int uTilesX;  // tiles of GENERATION_TILE pixels in a row
#include "bricks.glsl"          // VOLUME_BRICKS: a volume held as several textures
#include "reconstruction.glsl"

// The pixel's ray: origin o and direction d in eye space, the same in texture coordinates (ot,
// dt) and in world space, and the plane distance's rate c and offset d0 along it.
// kFirst and kLast: the planes it meets inside the box, computed once per view on the CPU
// (FrameSetup::sliceRange) so GL and the CPU reference take exactly the same samples.
struct Ray {
    vec3 o, d, ot, dt, oWorld, dWorld;
    float c, d0;
    int kFirst, kLast;
};
// A local of slab(), handed to the steps that need it.
Ray pixelRay(ivec2 px) {
    Ray r;
    vec2 ndc = (gl_FragCoord.xy + uWindowOffset) / uViewport * 2.0 - 1.0;
#ifdef PERSPECTIVE
    vec3 o = vec3(0.0);
    vec3 d = normalize(vec3(ndc.x * uTanHalfFov * uAspect, ndc.y * uTanHalfFov, -1.0));
#else
    vec3 o = vec3(ndc.x * uOrthoHalfHeight * uAspect, ndc.y * uOrthoHalfHeight, 0.0);
    vec3 d = vec3(0.0, 0.0, -1.0);
#endif
    r.o = o;
    r.d = d;
    r.ot = (uEyeToTex * vec4(o, 1.0)).xyz;
    r.dt = mat3(uEyeToTex) * d;
    r.c = -d.z;
    r.d0 = -o.z;
    r.dWorld = mat3(uEyeToWorld) * d;
    r.oWorld = (uEyeToWorld * vec4(o, 1.0)).xyz;
    ivec2 range = texelFetch(uSliceRange, px, 0).xy;
    r.kFirst = range.x;
    r.kLast = range.y;
    return r;
}
// The ray parameter of slice k's sample.
float sliceT(Ray r, int k) { return (uDmin + (float(k) + 0.5) * uStep - r.d0) / r.c; }

// Central differences of the normalised value at p, in index-axis units (world axes applied by
// the caller).
vec3 gradientAt(vec3 p) {
#ifdef GRADIENT_TEXTURE
    // Per-voxel differences with a ghost voxel on each side (see makeGradientTexture).
    return gradientTexel(p) * (2.0 * uGradAxis);
#else
    return vec3(sampleValue(p + vec3(uTexStep.x, 0.0, 0.0)) - sampleValue(p - vec3(uTexStep.x, 0.0, 0.0)),
                sampleValue(p + vec3(0.0, uTexStep.y, 0.0)) - sampleValue(p - vec3(0.0, uTexStep.y, 0.0)),
                sampleValue(p + vec3(0.0, 0.0, uTexStep.z)) - sampleValue(p - vec3(0.0, 0.0, uTexStep.z))) * uGradAxis;
#endif
}
