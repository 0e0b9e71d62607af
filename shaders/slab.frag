// One pass over a chunk of view-aligned slices [uKBegin, uKEnd] (M slices, or all of them when
// no halo is active): sample, classify, shade, tint by occlusive halos, composite front to back
// onto the colour so far, and seed the halos: the output seed is the max over the chunk's
// slices, max-blended into the cumulative seed image S (docs/halo-pipeline.md, "Seed
// accumulation", says why S is never cleared). The halo images hold HALO_GROUPS groups of four
// channels (layers of array textures, plain textures for one group: halo_images.glsl; channel j
// is component j % 4 of group j / 4).
// Feature defines: PERSPECTIVE, SHADING, HALOS, OCC_MASK, HV_TEXTURE, HD_TEXTURE, FOCUS with
// FOCUS_MASK (bit j: channel j has a focus point), LINKED_MASK (bit j: channel j's h_v follows the
// transfer function's opacity), BETA_WHOLE_j (edgeTerm),
// SEED_SUBSTEPS (seed samples per slice), SEED_CROSSINGS (seeds also at the contour crossings
// between consecutive slices, seedCrossing), LABEL_DISPLAY (labels hidden, tinted or recoloured),
// LABEL_MASK (bit j: halo j's seeds weighted by its label influence), CUT_FADE (seeds fade out towards the cut surfaces) with
// CUT_PLANES (how many clip planes; a constant, so the loop over them unrolls), PROFILE_FILTER
// (occlusive profiles box-filtered over the pixel's footprint in A), VOLUME_COLORS (a colour
// volume's own colours replace the transfer function's), MERGE_SEEDS (the chunk's seeds merged
// into S here), TILE_TERMINATION (tiles still below the tile termination opacity marked),
// PREV_POINT (the crossings' previous point kept from the last chunk, uPrevPoint), CUBIC_AXIS
// (Catmull-Rom along that index axis: reconstruction.glsl).
#include "common.glsl"
#define ACTIVE_MASK (OCC_MASK | EMI_MASK)
#define SMALLEST_NORMAL 1.17549435e-38
#define LOG2_POW_MIN_BASE (log2(POW_MIN_BASE))

layout(binding = UNIT_VOLUME) uniform sampler3D uVolume;   // normalised value, R16
layout(binding = UNIT_TF) uniform sampler1D uTF;           // straight RGBA, TF_SIZE entries
layout(binding = UNIT_COLOR) uniform sampler2D uColorIn;   // premultiplied colour so far
layout(binding = UNIT_ACCUMULATED) uniform HALO_IMAGE uAcc; // running max of the halo fields
layout(binding = UNIT_HV) uniform HALO_LUT uHv;      // h_v of each group's four halos
layout(binding = UNIT_HD) uniform HALO_LUT uHd;      // h_d of each group's four halos over a full turn
layout(binding = UNIT_SLICE_RANGE) uniform isampler2D uSliceRange;  // first and last plane index per pixel
layout(binding = UNIT_GRADIENT) uniform sampler3D uGradient;        // per-voxel central differences (GRADIENT_TEXTURE)
#ifdef VOLUME_COLORS
layout(binding = UNIT_COLOR_VOLUME) uniform sampler3D uColorVolume;  // the volume's own colours, RGB8
#endif

uniform mat4 uEyeToTex;
uniform mat4 uEyeToWorld;
uniform mat3 uWorldToEye;
uniform mat3 uAxes;        // world directions of the index axes
uniform vec2 uViewport;      // the full image (a tile is a window of it)
uniform vec2 uWindowOffset;  // this frame's pixel (0, 0) in the full image
uniform float uTanHalfFov;
uniform float uAspect;
uniform float uOrthoHalfHeight;
uniform float uDmin;
uniform float uStep;
uniform float uUnit;
uniform int uSliceCount;
uniform int uKBegin;
uniform int uKEnd;
uniform vec3 uTexStep;     // one voxel in texture coordinates
uniform vec3 uVolumeDims;
uniform vec3 uGradAxis;    // unit / (2 * spacing): central differences per voxel unit
uniform vec4 uLight;       // ambient, diffuse, specular, shininess
uniform float uTermination;
uniform float uTfMaxAlphaInv;
// Per group of four channels:
uniform vec4 uHaloAlpha[HALO_GROUPS];
uniform vec4 uHaloBeta[HALO_GROUPS];
uniform vec4 uLogGradScale[HALO_GROUPS];  // log2 of the seeds' gradient scales
uniform vec4 uGradScale[HALO_GROUPS];     // the seeds' gradient scales
uniform vec4 uHdMean[HALO_GROUPS];
uniform vec4 uFocus[MAX_HALOS];    // per channel: xyz focus point (world mm), w radius
uniform vec4 uFocusTransition[HALO_GROUPS];
uniform vec3 uCutLo;       // CUT_FADE: the crop box (texture coordinates; the whole box unless cropped)
uniform vec3 uCutHi;
uniform vec3 uExtent;      // the volume's box, mm
uniform vec4 uPlanes[MAX_CLIP_PLANES];  // eye space: kept where dot(xyz, p) <= w; CUT_PLANES of them
uniform float uCutFadeInv; // 1 / the fade distance, mm
#if defined(LABEL_DISPLAY) || defined(LABEL_MASK)
#define LABELS
layout(binding = UNIT_LABELS) uniform usampler3D uLabels;       // dense label index per voxel
layout(binding = UNIT_LABEL_TABLE) uniform sampler2D uLabelTable; // FramePlan::labelTable, one row each
#endif
#if defined(LABELS) && defined(LABEL_SOLID)
layout(binding = UNIT_SOLID_FIELD) uniform sampler3D uSolidField;  // solidLabelField, trilinear
#endif
#include "bricks.glsl"
#include "reconstruction.glsl"

layout(location = 0) out vec4 oColor;
layout(location = 1) out vec4 oSeed[HALO_GROUPS];  // the chunk's seeds, or with MERGE_SEEDS the new S
#ifdef PREV_POINT
// With SEED_CROSSINGS: the value and world gradient of the pixel's last slice sample so far, read
// and written at this texel only: the next chunk's first crossing starts from it, instead of
// sampling the volume and the gradients there again.
layout(binding = UNIT_PREV_POINT) uniform sampler2D uPrevPoint;
layout(location = 1 + HALO_GROUPS) out vec4 oPrevPoint;
vec4 gPrevPoint;
#endif

uniform int uTilesX;  // tiles of GENERATION_TILE pixels in a row
#ifdef MERGE_SEEDS
// The merge (halo_merge.frag) in the slab pass: S read and written at this texel only.
layout(binding = UNIT_SEED) uniform HALO_IMAGE uSeed;
layout(std430, binding = BUFFER_DIRTY_TILES) buffer DirtyTiles { uint dirty[]; };
#endif
#ifdef TILE_TERMINATION
// Tile termination (SlabPass.h): the tiles with a pixel still below uTileTermination opacity.
layout(std430, binding = BUFFER_OPEN_TILES) buffer OpenTiles { uint open[]; };
uniform float uTileTermination;
#endif

// Channel j's focus weight (a channel of FOCUS_MASK) at world point pw.
float focusWeight(int j, vec3 pw) {
    float r = length(pw - uFocus[j].xyz);
    float tr = uFocusTransition[j >> 2][j & 3];
    if (!(tr > 0.0)) return r <= uFocus[j].w ? 1.0 : 0.0;
    float t = clamp((r - uFocus[j].w) / tr, 0.0, 1.0);
    return 1.0 - t * t * (3.0 - 2.0 * t);
}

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

#ifdef LABELS
// The label tables at p: the entries of the labels of the 8 voxels around it (nearest lookups,
// clamped at the edges) blended with the trilinear weights, so a label's boundary is a smooth
// ramp (CpuReference.cpp, LabelSampler). Inside a label one lookup does. hGrad[g] receives the
// gradient of the blended h_l of group g's four channels along the index axes (per voxel).
void labelsAt(vec3 p, out vec4 halo[HALO_GROUPS], out vec4 color, out vec2 show, out mat3x4 hGrad[HALO_GROUPS]) {
    vec3 u = p * uVolumeDims - 0.5;
    vec3 fl = floor(u);
    vec3 w = u - fl;
    ivec3 i0 = ivec3(fl), hi = ivec3(uVolumeDims) - 1;
    int l[8];
    bool same = true;
    for (int c = 0; c < 8; ++c) {
        l[c] = int(labelFetch(clamp(i0 + ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1), ivec3(0), hi)));
        same = same && l[c] == l[0];
    }
    for (int g = 0; g < HALO_GROUPS; ++g) hGrad[g] = mat3x4(0.0);
    if (same) {
        for (int g = 0; g < HALO_GROUPS; ++g) halo[g] = texelFetch(uLabelTable, ivec2(l[0], LABEL_ROW_HALO + g), 0);
        color = texelFetch(uLabelTable, ivec2(l[0], LABEL_ROW_COLOR), 0);
        show = texelFetch(uLabelTable, ivec2(l[0], LABEL_ROW_SHOW), 0).rg;
        return;
    }
    for (int g = 0; g < HALO_GROUPS; ++g) halo[g] = vec4(0.0);
    color = vec4(0.0);
    show = vec2(0.0);
    for (int c = 0; c < 8; ++c) {
        vec3 s = vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        vec3 t = mix(1.0 - w, w, s);
        float wt = t.x * t.y * t.z;
        vec3 sg = 2.0 * s - 1.0;  // d t / d w along each axis
        for (int g = 0; g < HALO_GROUPS; ++g) {
            vec4 h = texelFetch(uLabelTable, ivec2(l[c], LABEL_ROW_HALO + g), 0);
            hGrad[g][0] += (sg.x * t.y * t.z) * h;
            hGrad[g][1] += (t.x * sg.y * t.z) * h;
            hGrad[g][2] += (t.x * t.y * sg.z) * h;
            halo[g] += wt * h;
        }
        color += wt * texelFetch(uLabelTable, ivec2(l[c], LABEL_ROW_COLOR), 0);
        show += wt * texelFetch(uLabelTable, ivec2(l[c], LABEL_ROW_SHOW), 0).rg;
    }
}
#ifdef LABEL_SOLID
// Central differences of the solid labels' blurred field, index-axis units (as gradientAt).
vec3 solidGradientAt(vec3 p) {
    return vec3(solidRead(p + vec3(uTexStep.x, 0.0, 0.0)) - solidRead(p - vec3(uTexStep.x, 0.0, 0.0)),
                solidRead(p + vec3(0.0, uTexStep.y, 0.0)) - solidRead(p - vec3(0.0, uTexStep.y, 0.0)),
                solidRead(p + vec3(0.0, 0.0, uTexStep.z)) - solidRead(p - vec3(0.0, 0.0, uTexStep.z))) * uGradAxis;
}
#endif
// The transfer function's colour with the labels applied: recoloured, hidden, faded or made solid
// (show: the opacity factor and the least opacity).
vec4 labelled(vec4 tf, vec4 color, vec2 show) {
#ifdef LABEL_DISPLAY
    return vec4(tf.rgb * (1.0 - color.a) + color.rgb, max(tf.a * show.x, show.y));
#else
    return tf;
#endif
}
#endif

#ifdef CUT_FADE
// Seeds fade in with the distance from the nearest cut surface (docs/halo-pipeline.md). Along the
// pixel's ray every distance (to a face of the crop box, mm; to a clip plane) is affine in the ray
// parameter t: cutRay sets their values at t = 0 and their slopes once a pixel, so a sample pays
// a multiply-add a surface instead of its point's distances.
vec3 gCutLo, gCutHi, gCutSlope;  // the crop box's faces: distances lo + t slope, hi - t slope
#if CUT_PLANES > 0
vec2 gCutPlane[CUT_PLANES];      // a clip plane's distance x - t y
#endif
void cutRay(vec3 ot, vec3 dt, vec3 o, vec3 d) {
    gCutLo = (ot - uCutLo) * uExtent;
    gCutHi = (uCutHi - ot) * uExtent;
    gCutSlope = dt * uExtent;
#if CUT_PLANES > 0
    for (int i = 0; i < CUT_PLANES; ++i) gCutPlane[i] = vec2(uPlanes[i].w - dot(uPlanes[i].xyz, o), dot(uPlanes[i].xyz, d));
#endif
}
// The cut weight at ray parameter t.
float cutWeight(float t) {
    vec3 lo = gCutLo + t * gCutSlope, hi = gCutHi - t * gCutSlope;
    float d = min(min(min(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
#if CUT_PLANES > 0
    for (int i = 0; i < CUT_PLANES; ++i) d = min(d, gCutPlane[i].x - t * gCutPlane[i].y);
#endif
    float w = clamp(d * uCutFadeInv, 0.0, 1.0);
    return w * w * (3.0 - 2.0 * w);
}
#else
void cutRay(vec3 ot, vec3 dt, vec3 o, vec3 d) {}
float cutWeight(float t) { return 1.0; }
#endif

#ifdef HALOS
#define CHANNELS (4 * HALO_GROUPS)
// h_v of every group's halos at value f (the transfer function's opacity tfa for linked ones).
void valueInfluence(float f, float tfa, out vec4 hv[HALO_GROUPS]) {
    for (int g = 0; g < HALO_GROUPS; ++g) {
        hv[g] = vec4(1.0);
#ifdef HV_TEXTURE
        hv[g] = haloLut(uHv, (f * float(HV_SIZE - 1) + 0.5) / float(HV_SIZE), g);
#endif
        hv[g] = mix(hv[g], vec4(tfa * uTfMaxAlphaInv), GROUP_ON(LINKED_MASK, g));
    }
}
// h_p of every group's halos at world position pw.
void positionInfluence(vec3 pw, out vec4 hp[HALO_GROUPS]) {
    for (int g = 0; g < HALO_GROUPS; ++g) {
        hp[g] = vec4(1.0);
    }
#ifdef FOCUS
    // Only the channels with a focus (FOCUS_MASK, bit j), each with a constant channel.
#define FOCUS_CHANNEL(j) if (((FOCUS_MASK >> (j)) & 1) != 0) hp[(j) >> 2][(j) & 3] = focusWeight(j, pw);
    EACH_CHANNEL(FOCUS_CHANNEL)
#endif
}
// Whether a point can seed at all: an active channel with h_v > 0 and h_p > 0. Where it cannot,
// the seed is 0 whatever the gradient and the cut weight, which are then not computed.
bool canSeed(vec4 hv[HALO_GROUPS], vec4 hp[HALO_GROUPS]) {
    bool any_ = false;
    for (int g = 0; g < HALO_GROUPS; ++g) any_ = any_ || any(greaterThan(mix(vec4(0.0), min(hv[g], hp[g]), GROUP_ON(ACTIVE_MASK, g)), vec4(0.0)));
    return any_;
}
// Where h_d is read for an eye-space normal ne: x the coordinate in the direction tables (turns
// from +y towards +x), y 1 where it is defined and 0 where the projected normal vanishes (h_d
// takes its mean there).
vec2 directionCoord(bool hasNormal, vec3 ne) {
#ifdef HD_TEXTURE
    if (hasNormal && dot(ne.xy, ne.xy) > DIRECTION_EPSILON) return vec2(atan(ne.x, ne.y) * 0.15915494309189535, 1.0);
#endif
    return vec2(0.0);
}
// h_d of group g at direction coordinate u (directionCoord).
vec4 directionInfluence(int g, vec2 u) {
#ifdef HD_TEXTURE
    if (u.y > 0.0) return haloLut(uHd, u.x, g);
#endif
    return uHdMean[g];
}
// x^n for a whole n from 1 to 127 by squaring (n a constant: the tests on its bits fold).
float powWhole(float x, int n) {
    float r = 1.0;
    for (int i = 0; i < 7; ++i) {
        if (((n >> i) & 1) != 0) r *= x;
        x *= x;
    }
    return r;
}
// Channel j's edge term min(K, (gm s)^alpha (1 - ndv)^beta) at gradient magnitude gm (lg: its
// log2) and x = 1 - ndv (lc: log2 of max(x, POW_MIN_BASE)), as guardedPow(gm s, alpha)
// guardedPow(x, beta) = 2^(Ea + Eb) (docs/halo-pipeline.md, "Seed"). With alpha 1 and a whole
// beta, the product itself: gm s, and x^beta by squaring; the logarithms and the exp2 were most
// of a seed's work on llvmpipe. The two differ only below guardedPow's least value,
// 2^POW_MIN_EXPONENT, and in rounding. betaWhole: BETA_WHOLE_j, channel j's beta where it is a
// whole number from 1 to 64 and alpha is 1 (the templates' 1 and 32), else 0; a literal, so the
// choice folds (read from a constant array, it did not). At a crossing (a constant) x is 1 or 0,
// and its power x itself.
float edgeTerm(int j, int betaWhole, float gm, float lg, float x, float lc, bool crossing) {
    int g = j >> 2, c = j & 3;
    if (betaWhole > 0)
        return min(SEED_EDGE_CAP, max(gm * uGradScale[g][c], POW_MIN_BASE) *
                                      (crossing ? x : powWhole(max(x, POW_MIN_BASE), betaWhole)));
    float ea = clamp(uHaloAlpha[g][c] * max(lg + uLogGradScale[g][c], LOG2_POW_MIN_BASE), POW_MIN_EXPONENT, POW_MAX_EXPONENT);
    float eb = clamp(uHaloBeta[g][c] * lc, POW_MIN_EXPONENT, POW_MAX_EXPONENT);
    return min(SEED_EDGE_CAP, exp2(ea + eb));
}
// The seeds of every halo at one point from h_v, h_p, the world gradient g and the world ray
// direction dWorld, times the cut weight, max-ed into S. crossing (a constant): g is the gradient
// at a seed crossing (seedCrossing), perpendicular to the ray by construction, so n.v is 0 there
// (in float it was a rounding error of the order of 1e-7) and its power is not taken.
void seedAt(vec4 hv[HALO_GROUPS], vec4 hp[HALO_GROUPS], vec3 g, vec3 dWorld, float cut, bool crossing,
            inout vec4 S[HALO_GROUPS]) {
    float gm = length(g);
    bool hasNormal = gm > GRADIENT_EPSILON;
    vec3 n = hasNormal ? -g / gm : vec3(0.0);
    float ndv = !hasNormal ? 1.0 : crossing ? 0.0 : abs(dot(n, dWorld));
    vec2 hdU = directionCoord(hasNormal, uWorldToEye * n);  // one atan for every group
    // Edge term (gm s)^alpha (1 - ndv)^beta, capped (edgeTerm): the logarithms of gm and of
    // 1 - ndv are shared by the channels that need them (log2 s is a uniform; channels squaring
    // leave them unused), and only the active channels are computed.
    float lg = log2(max(gm, SMALLEST_NORMAL));
    float lc = crossing ? (hasNormal ? 0.0 : LOG2_POW_MIN_BASE) : log2(max(1.0 - ndv, POW_MIN_BASE));
    // Channel by channel with constant channels (SEED_CHANNEL), so the choice of edgeTerm's form
    // folds: written as loops over the channels, they were not unrolled once edgeTerm had two
    // forms, and llvmpipe ran both for every channel, masked (a one-halo slab 1.7x slower).
    vec4 hd[HALO_GROUPS], s[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) {
        hd[g] = GROUP_BITS(ACTIVE_MASK, g) != 0 ? directionInfluence(g, hdU) : vec4(0.0);
        s[g] = vec4(0.0);
    }
#define SEED_CHANNEL(j) \
    if (((ACTIVE_MASK >> (j)) & 1) != 0) \
        s[(j) >> 2][(j) & 3] = clamp(hv[(j) >> 2][(j) & 3] * hd[(j) >> 2][(j) & 3] * hp[(j) >> 2][(j) & 3] * \
                                     edgeTerm(j, BETA_WHOLE_##j, gm, lg, 1.0 - ndv, lc, crossing), 0.0, 1.0);
    EACH_CHANNEL(SEED_CHANNEL)
    for (int g = 0; g < HALO_GROUPS; ++g) S[g] = max(S[g], s[g] * cut);
}
#ifdef LABEL_MASK
// The seed of a channel limited to labels: the edges of its label influence h_l seed it, not the
// data's (docs/halo-pipeline.md, "Label influence"): edge term min(1, |grad h_l|) times the
// contour term of h_l's own normal. gl is the world gradient of channel j's h_l.
float labelSeedAt(int j, float hv, float hp, vec3 gl, vec3 dWorld) {
    float gm = length(gl);
    if (!(gm > GRADIENT_EPSILON)) return 0.0;
    vec3 n = -gl / gm;
    float hd = directionInfluence(j >> 2, directionCoord(true, uWorldToEye * n))[j & 3];
    float edge = min(1.0, gm) * guardedPow(1.0 - abs(dot(n, dWorld)), uHaloBeta[j >> 2][j & 3]);
    return clamp(hv * hd * hp * edge, 0.0, 1.0);
}
// seedAt with the label channels' seeds from their h_l (hGrad: index-axis gradients).
void seedsWithLabels(vec4 hv[HALO_GROUPS], vec4 hp[HALO_GROUPS], vec3 g, vec3 dWorld, mat3x4 hGrad[HALO_GROUPS], float cut,
                     inout vec4 S[HALO_GROUPS]) {
    vec4 s[HALO_GROUPS];
    for (int gi = 0; gi < HALO_GROUPS; ++gi) s[gi] = vec4(0.0);
    seedAt(hv, hp, g, dWorld, 1.0, false, s);
    for (int j = 0; j < CHANNELS; ++j)
        if (((LABEL_MASK >> j) & 1) != 0) {
            int gi = j >> 2, c = j & 3;
            vec3 gl = uAxes * (vec3(hGrad[gi][0][c], hGrad[gi][1][c], hGrad[gi][2][c]) * (2.0 * uGradAxis));
            s[gi][c] = labelSeedAt(j, hv[gi][c], hp[gi][c], gl, dWorld);
        }
    for (int gi = 0; gi < HALO_GROUPS; ++gi) S[gi] = max(S[gi], s[gi] * cut);
}
#define SEEDS(hv, hp, g, dWorld, hGrad, cut, S) seedsWithLabels(hv, hp, g, dWorld, hGrad, cut, S)
#else
#define SEEDS(hv, hp, g, dWorld, hGrad, cut, S) seedAt(hv, hp, g, dWorld, cut, false, S)
#endif

#ifdef SEED_CROSSINGS
// Seed crossings (docs/halo-pipeline.md): the inputs of a slice sample's seed, kept for the
// crossing between it and the next slice's sample.
struct SeedPoint {
    vec4 hv[HALO_GROUPS], hp[HALO_GROUPS];
    vec3 g;    // world gradient
    float gv;  // its component along the ray, g.v (each point's once: a crossing reads two)
    float cut;
};
// Where the gradient's component along the ray changes sign between two consecutive slice
// samples, the contour term (1 - |n.v|)^beta peaks in between, where the samples miss it: the
// seed there, from the inputs of the two interpolated linearly to the crossing (where the
// interpolated gradient is perpendicular to the ray). Channels seeded by their labels' edges
// are left to the samples.
void seedCrossing(SeedPoint a, SeedPoint b, vec3 dWorld, inout vec4 S[HALO_GROUPS]) {
    float da = a.gv, db = b.gv;
    if (!(da * db < 0.0)) return;
    float u = da / (da - db);
    vec4 hv[HALO_GROUPS], hp[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) {
        hv[g] = mix(a.hv[g], b.hv[g], u);
        hp[g] = mix(a.hp[g], b.hp[g], u);
    }
    float cut = mix(a.cut, b.cut, u);
    if (!(cut > 0.0) || !canSeed(hv, hp)) return;
#ifdef LABEL_MASK
    vec4 s[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) s[g] = vec4(0.0);
    seedAt(hv, hp, mix(a.g, b.g, u), dWorld, cut, true, s);
    for (int j = 0; j < CHANNELS; ++j)
        if (((LABEL_MASK >> j) & 1) != 0) s[j >> 2][j & 3] = 0.0;
    for (int g = 0; g < HALO_GROUPS; ++g) S[g] = max(S[g], s[g]);
#else
    seedAt(hv, hp, mix(a.g, b.g, u), dWorld, cut, true, S);
#endif
}
#endif
#endif

// The transfer function's colour and opacity at p of value f (the volume's own colours where it
// has them; the opacity stays the transfer function's), labels applied. solidShow: a solid
// label's least opacity there (0 elsewhere); lGrad: the gradients of the labels' h_l (written
// only with LABELS, read only with LABEL_MASK).
vec4 classifiedAt(vec3 p, float f, out float solidShow, out mat3x4 lGrad[HALO_GROUPS]) {
    vec4 tf = texture(uTF, (f * float(TF_SIZE - 1) + 0.5) / float(TF_SIZE));
#ifdef VOLUME_COLORS
    tf.rgb = colorRead(p);
#endif
    solidShow = 0.0;
#ifdef LABELS
    vec4 lHalo[HALO_GROUPS], lColor;
    vec2 lShow;
    labelsAt(p, lHalo, lColor, lShow, lGrad);
    tf = labelled(tf, lColor, lShow);
    solidShow = lShow.y;
#endif
    return tf;
}

// The transfer function's opacity at p of value f, labels applied: what h_v reads at a point that
// seeds without being composited (the last chunk's sample, seed sub-samples). lGrad as in
// classifiedAt.
float seedOpacityAt(vec3 p, float f, out mat3x4 lGrad[HALO_GROUPS]) {
    float tfa = texture(uTF, (f * float(TF_SIZE - 1) + 0.5) / float(TF_SIZE)).a;
#ifdef LABELS
    vec4 lHalo[HALO_GROUPS], lColor;
    vec2 lShow;
    labelsAt(p, lHalo, lColor, lShow, lGrad);
    tfa = labelled(vec4(0.0, 0.0, 0.0, tfa), lColor, lShow).a;
#endif
    return tfa;
}

#if defined(HALOS) && defined(SEED_CROSSINGS)
// The seed inputs at texture point p (world point pWorld, ray parameter t) of a point that seeds
// without being composited: the last chunk's sample, a seed sub-step. lGrad as in classifiedAt.
SeedPoint seedPointAt(vec3 p, vec3 pWorld, float t, vec3 dWorld, out mat3x4 lGrad[HALO_GROUPS]) {
    SeedPoint s;
    float f = sampleValue(p);
    valueInfluence(f, seedOpacityAt(p, f, lGrad), s.hv);
    positionInfluence(pWorld, s.hp);
    s.g = uAxes * gradientAt(p);
    s.gv = dot(s.g, dWorld);
    s.cut = cutWeight(t);
    return s;
}
#ifdef PREV_POINT
// seedPointAt of a point whose value f and world gradient g are known (the last chunk's sample).
SeedPoint seedPointOf(float f, vec3 g, vec3 p, vec3 pWorld, float t, vec3 dWorld) {
    SeedPoint s;
    mat3x4 lGrad[HALO_GROUPS];
    valueInfluence(f, seedOpacityAt(p, f, lGrad), s.hv);
    positionInfluence(pWorld, s.hp);
    s.g = g;
    s.gv = dot(g, dWorld);
    s.cut = cutWeight(t);
    return s;
}
#endif
#endif

// A sample's colour: tf (classified, labels applied) shaded with the normal of the world
// gradient g (a solid label's own where solidShow > 0), tinted by the occlusive halos
// (rgb * occKeep + occAdd).
vec3 shadedColor(vec3 p, vec4 tf, vec3 g, float solidShow, vec3 dWorld, float occKeep, vec3 occAdd) {
    float gm = length(g);
    bool hasNormal = gm > GRADIENT_EPSILON;
    vec3 n = hasNormal ? -g / gm : vec3(0.0);
#ifdef LABEL_SOLID
    // Within a solid label its blurred field's normal shades it (the tissue inside is noise,
    // the label map a staircase).
    if (solidShow > 0.0) {
        vec3 gs = uAxes * solidGradientAt(p);
        if (length(gs) > GRADIENT_EPSILON) {
            n = -normalize(gs);
            hasNormal = true;
        }
    }
#endif
    vec3 rgb = tf.rgb;
#ifdef SHADING
    if (hasNormal) {
        float ndl = abs(dot(n, dWorld));  // = |n.(-v)| exactly; written as the seed's n.v, computed once
        rgb = clamp(rgb * (uLight.x + uLight.y * ndl) + vec3(uLight.z * guardedPow(ndl, uLight.w)), 0.0, 1.0);
    }
#endif
#if OCC_MASK != 0
    rgb = rgb * occKeep + occAdd;
#endif
    return rgb;
}

#if OCC_MASK != 0
// Occlusive channel j's tint at the pixel (running max acc, its footprint wAcc where the
// channel's profile is filtered: FILTER_MASK, FramePlan::filterMask) folded into the affine map
// rgb * occKeep + occAdd, after the channels before it.
void occlusiveTint(int j, vec4 acc[HALO_GROUPS], vec4 wAcc[HALO_GROUPS], inout float occKeep, inout vec3 occAdd) {
    int g = j >> 2, c = j & 3;
    vec4 o = ((FILTER_MASK >> j) & 1) != 0 ? mapProfileFiltered(j, acc[g][c], wAcc[g][c]) : mapProfile(j, acc[g][c]);
    occAdd = occAdd * (1.0 - o.a) + o.rgb * o.a;
    occKeep *= 1.0 - o.a;
}
#endif
// The pixel's chunk: the colour I composited over it and the max S of its seeds.
void slab(ivec2 px, out vec4 I, out vec4 S[HALO_GROUPS]) {
    I = texelFetch(uColorIn, px, 0);
    for (int g = 0; g < HALO_GROUPS; ++g) S[g] = vec4(0.0);
    vec2 ndc = (gl_FragCoord.xy + uWindowOffset) / uViewport * 2.0 - 1.0;
#ifdef PERSPECTIVE
    vec3 o = vec3(0.0);
    vec3 d = normalize(vec3(ndc.x * uTanHalfFov * uAspect, ndc.y * uTanHalfFov, -1.0));
#else
    vec3 o = vec3(ndc.x * uOrthoHalfHeight * uAspect, ndc.y * uOrthoHalfHeight, 0.0);
    vec3 d = vec3(0.0, 0.0, -1.0);
#endif
    // The planes this pixel's ray meets inside the box, computed once per view on the CPU
    // (FrameSetup::sliceRange) so GL and the CPU reference take exactly the same samples.
    ivec2 range = texelFetch(uSliceRange, px, 0).xy;
    int kFirst = range.x, kLast = range.y;
    vec3 ot = (uEyeToTex * vec4(o, 1.0)).xyz;
    vec3 dt = mat3(uEyeToTex) * d;
    float c = -d.z, d0 = -o.z;
    int ka = max(kFirst, uKBegin), kb = min(kLast, uKEnd);
    if (ka > kb || I.a >= uTermination) return;
    vec3 dWorld = mat3(uEyeToWorld) * d;
    vec3 oWorld = (uEyeToWorld * vec4(o, 1.0)).xyz;
    cutRay(ot, dt, o, d);
    float expo = (uStep / c) / uUnit;
    // The occlusive tints in channel order, rgb -> mix(rgb, c_j, a_j) for each, folded into one
    // affine map rgb * occKeep + occAdd (constant over the chunk; the CPU reference mixes them
    // one by one).
    float occKeep = 1.0;
    vec3 occAdd = vec3(0.0);
#if OCC_MASK != 0
    vec4 acc[HALO_GROUPS], wAcc[HALO_GROUPS];
    for (int g = 0; g < HALO_GROUPS; ++g) {
        if (GROUP_BITS(OCC_MASK, g) == 0) continue;
        acc[g] = haloFetch(uAcc, px, g);
        wAcc[g] = vec4(0.0);
#ifdef PROFILE_FILTER
        if (GROUP_BITS(OCC_MASK & FILTER_MASK, g) != 0) wAcc[g] = fieldFootprint(uAcc, px, g);
#endif
    }
    // Channel by channel with constant channels, as the update's composite (halo_update.frag):
    // a loop with a test on OCC_MASK ran every channel's lookup, masked.
#define TINT(j) if (((OCC_MASK >> (j)) & 1) != 0) occlusiveTint(j, acc, wAcc, occKeep, occAdd);
    EACH_CHANNEL(TINT)
#endif
#ifdef SEED_CROSSINGS
    // The previous slice's sample, for the crossing between it and the chunk's first: the last
    // chunk's, taken again here (its seed inputs only).
    SeedPoint prev;
    bool hasPrev = ka > kFirst;
    if (hasPrev) {
        float t = (uDmin + (float(ka - 1) + 0.5) * uStep - d0) / c;
#ifdef PREV_POINT
        prev = seedPointOf(gPrevPoint.x, gPrevPoint.yzw, ot + t * dt, oWorld + t * dWorld, t, dWorld);
#else
        mat3x4 lG[HALO_GROUPS];
        prev = seedPointAt(ot + t * dt, oWorld + t * dWorld, t, dWorld, lG);
#endif
    }
#endif
    // do-while: llvmpipe runs a for loop's body once more with every pixel masked off before it
    // leaves (its loops test at the end); the pixels without a sample in the chunk returned above.
    int k = ka;
#ifdef SURFACE_SUBSAMPLES
    // Surface sub-samples (RenderSettings::surfaceSubsamples): where slice sample k's segment
    // weighs enough in the pixel, the segment from the previous slice's sample to it is
    // composited as SURFACE_SUBSAMPLES sub-samples, k's own the last. They are iterations of
    // this loop (sub: which sub-sample, 0 for a slice sample), each a point classified and
    // shaded like a sample, so they cost only the pixels that need them: llvmpipe runs a loop
    // until its last pixel is done but the body of an if, or of an inner loop, for every pixel
    // of its SIMD block (3.2x the frame without halos with an if, 1.8x with an inner loop of no
    // iterations where none is needed; bench/README.md).
    int sub = 0;
    vec4 pending = vec4(0.0);  // sample k's colour and opacity over its part of the step
    float e = expo / float(SURFACE_SUBSAMPLES);
#else
    const int sub = 0;
#endif
    do {
        float t = (uDmin + (float(k) + 0.5) * uStep - d0) / c;
#ifdef SURFACE_SUBSAMPLES
        if (sub > 0) t -= (1.0 - float(sub) / float(SURFACE_SUBSAMPLES)) * uStep / c;
#endif
        vec3 p = ot + t * dt;
        float f = sampleValue(p);
        float solidShow;
        mat3x4 lGrad[HALO_GROUPS];
        vec4 tf = classifiedAt(p, f, solidShow, lGrad);
        float a = 1.0 - pow(1.0 - clamp(tf.a, 0.0, 1.0), expo);
        vec3 g = uAxes * gradientAt(p);
        vec3 rgb = shadedColor(p, tf, g, solidShow, dWorld, occKeep, occAdd);
        bool isSample = sub == 0;
#ifdef SURFACE_SUBSAMPLES
        if (!isSample) {
            float ws = (1.0 - I.a) * (1.0 - pow(1.0 - clamp(tf.a, 0.0, 1.0), e));
            I += vec4(rgb * ws, ws);
            if (++sub == SURFACE_SUBSAMPLES) {  // the segment's last: sample k itself
                float wk = (1.0 - I.a) * pending.a;
                I += vec4(pending.rgb * wk, wk);
                sub = 0;
            }
        } else if ((1.0 - I.a) * a >= SURFACE_SUBSAMPLE_WEIGHT && k > kFirst) {
            pending = vec4(rgb, 1.0 - pow(1.0 - clamp(tf.a, 0.0, 1.0), e));
            sub = 1;
        } else
#endif
        {
            float w = (1.0 - I.a) * a;
            I += vec4(rgb * w, w);
        }
#ifdef HALOS
        if (isSample) {  // the seeds stay at the slice samples
            vec4 hv[HALO_GROUPS], hp[HALO_GROUPS];
            valueInfluence(f, tf.a, hv);
            positionInfluence(oWorld + t * dWorld, hp);
#ifdef SEED_CROSSINGS
            SeedPoint cur;
            cur.hv = hv;
            cur.hp = hp;
            cur.g = g;
            cur.gv = dot(g, dWorld);
            // At every sample, also where it cannot seed: taking it only where a seed or a crossing
            // needs it made no measurable difference (halo-bench table1, 256^2, M 4, two rounds).
            cur.cut = cutWeight(t);
#if SEED_SUBSTEPS > 1
            // Seed sub-steps on the segment from the previous point to this sample, in ray
            // order, each a seed point of its own: the crossings are looked for between every two
            // consecutive points, so pairs of sign changes within a slice step are not missed.
            if (hasPrev) {
                for (int i = 1; i < SEED_SUBSTEPS; ++i) {
                    float ts = t - (1.0 - float(i) / float(SEED_SUBSTEPS)) * uStep / c;
                    mat3x4 lGs[HALO_GROUPS];
                    SeedPoint sp = seedPointAt(ot + ts * dt, oWorld + ts * dWorld, ts, dWorld, lGs);
                    if (sp.cut > 0.0 && canSeed(sp.hv, sp.hp)) SEEDS(sp.hv, sp.hp, sp.g, dWorld, lGs, sp.cut, S);
                    seedCrossing(prev, sp, dWorld, S);
                    prev = sp;
                }
            }
#endif
            if (cur.cut > 0.0 && canSeed(hv, hp)) SEEDS(hv, hp, g, dWorld, lGrad, cur.cut, S);
            if (hasPrev) seedCrossing(prev, cur, dWorld, S);
            prev = cur;
            hasPrev = true;
#ifdef PREV_POINT
            gPrevPoint = vec4(f, g);
#endif
#else
            if (canSeed(hv, hp)) {
                float cut = cutWeight(t);
                if (cut > 0.0) SEEDS(hv, hp, g, dWorld, lGrad, cut, S);
            }
#endif
#if SEED_SUBSTEPS > 1 && !defined(SEED_CROSSINGS)
            // More seed samples within the slice's segment (offsets (i + 0.5) / n - 0.5 of a slice
            // step; the centre is the sample above when n is odd), so thin contours are not missed
            // between slices. The first and last slice of the ray keep to their inner half, inside
            // the clipped segment.
            for (int i = 0; i < SEED_SUBSTEPS; ++i) {
                float off = (float(i) + 0.5) / float(SEED_SUBSTEPS) - 0.5;
                if (abs(off) < SUBSTEP_CENTRE || (k == kFirst && off < 0.0) || (k == kLast && off > 0.0)) continue;
                float ts = t + off * uStep / c;
                vec3 ps = ot + ts * dt;
                float fs = sampleValue(ps);
                mat3x4 lGs[HALO_GROUPS];
                vec4 hvs[HALO_GROUPS], hps[HALO_GROUPS];
                valueInfluence(fs, seedOpacityAt(ps, fs, lGs), hvs);
                positionInfluence(oWorld + ts * dWorld, hps);
                if (!canSeed(hvs, hps)) continue;
                float cuts = cutWeight(ts);
                if (cuts > 0.0) SEEDS(hvs, hps, uAxes * gradientAt(ps), dWorld, lGs, cuts, S);
            }
#endif
        }
#endif
        if (sub == 0 && I.a >= uTermination) break;
    } while (sub > 0 || ++k <= kb);
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 I, S[HALO_GROUPS];
#ifdef PREV_POINT
    gPrevPoint = texelFetch(uPrevPoint, px, 0);
#endif
    slab(px, I, S);
    oColor = I;
#ifdef PREV_POINT
    oPrevPoint = gPrevPoint;
#endif
#ifdef MERGE_SEEDS
    bool grew = false;
    for (int g = 0; g < HALO_GROUPS; ++g) {
        vec4 old = haloFetch(uSeed, px, g);
        grew = grew || any(greaterThan(S[g], old));
        oSeed[g] = max(S[g], old);
    }
    if (grew) dirty[MARK_INDEX(px)] = 1u;
#else
    for (int g = 0; g < HALO_GROUPS; ++g) oSeed[g] = S[g];
#endif
#ifdef TILE_TERMINATION
    if (I.a < uTileTermination) open[TILE_INDEX(px)] = 1u;
#endif
}
