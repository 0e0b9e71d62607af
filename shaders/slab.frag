// One pass over a chunk of view-aligned slices [uKBegin, uKEnd] (M slices, or all of them when
// no halo is active): sample, classify, shade, tint by occlusive halos, composite front to back
// onto the colour so far, and seed the halos: the output seed is the max over the chunk's
// slices, max-blended into the cumulative seed image S (see CpuReference.cpp for why S is
// never cleared).
// Feature defines: PERSPECTIVE, SHADING, HALOS, OCC_MASK, HV_TEXTURE, HD_TEXTURE, FOCUS,
// SEED_SUBSTEPS (seed samples per slice).
#include "common.glsl"

layout(binding = 0) uniform sampler3D uVolume;   // normalised value, R16
layout(binding = 1) uniform sampler1D uTF;       // straight RGBA, 4096 entries
layout(binding = 2) uniform sampler2D uColorIn;  // premultiplied colour so far
layout(binding = 3) uniform sampler2D uAcc;      // running max of the halo fields
layout(binding = 5) uniform sampler1D uHv;       // h_v of the four halos
layout(binding = 6) uniform sampler1D uHd;       // h_d of the four halos over a full turn
layout(binding = 7) uniform isampler2D uSliceRange;  // first and last plane index per pixel
layout(binding = 8) uniform sampler3D uGradient;     // per-voxel central differences (GRADIENT_TEXTURE)

uniform mat4 uEyeToTex;
uniform mat4 uEyeToWorld;
uniform mat3 uWorldToEye;
uniform mat3 uAxes;        // world directions of the index axes
uniform vec2 uViewport;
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
uniform vec4 uActive;      // 1 for active halo channels
uniform vec4 uLinked;      // 1 where h_v follows the transfer function's opacity
uniform vec4 uHaloAlpha;
uniform vec4 uHaloBeta;
uniform vec4 uGradScale;
uniform vec4 uHdMean;
uniform vec4 uFocus[4];    // xyz focus point (world mm), w radius
uniform vec4 uFocusTransition;
uniform vec4 uFocusEnabled;

layout(location = 0) out vec4 oColor;
layout(location = 1) out vec4 oSeed;

float focusWeight(int j, vec3 pw) {
    if (uFocusEnabled[j] == 0.0) return 1.0;
    float r = length(pw - uFocus[j].xyz);
    if (!(uFocusTransition[j] > 0.0)) return r <= uFocus[j].w ? 1.0 : 0.0;
    float t = clamp((r - uFocus[j].w) / uFocusTransition[j], 0.0, 1.0);
    return 1.0 - t * t * (3.0 - 2.0 * t);
}

// Central differences of the normalised value at p, in index-axis units (world axes applied by
// the caller).
vec3 gradientAt(vec3 p) {
#ifdef GRADIENT_TEXTURE
    // Per-voxel differences with a ghost voxel on each side (see makeGradientTexture).
    return texture(uGradient, (p * uVolumeDims + 1.0) / (uVolumeDims + 2.0)).xyz * (2.0 * uGradAxis);
#else
    return vec3(texture(uVolume, p + vec3(uTexStep.x, 0.0, 0.0)).r - texture(uVolume, p - vec3(uTexStep.x, 0.0, 0.0)).r,
                texture(uVolume, p + vec3(0.0, uTexStep.y, 0.0)).r - texture(uVolume, p - vec3(0.0, uTexStep.y, 0.0)).r,
                texture(uVolume, p + vec3(0.0, 0.0, uTexStep.z)).r - texture(uVolume, p - vec3(0.0, 0.0, uTexStep.z)).r) * uGradAxis;
#endif
}

#ifdef HALOS
// The seeds of the four halos at one point: value f, transfer-function opacity tfa, world
// gradient g, world position pw, world ray direction dWorld.
vec4 seedAt(float f, float tfa, vec3 g, vec3 pw, vec3 dWorld) {
    float gm = length(g);
    bool hasNormal = gm > 1e-6;
    vec3 n = hasNormal ? -g / gm : vec3(0.0);
    float ndv = hasNormal ? abs(dot(n, dWorld)) : 1.0;
    vec4 hv = vec4(1.0);
#ifdef HV_TEXTURE
    hv = texture(uHv, (f * 1023.0 + 0.5) / 1024.0);
#endif
    hv = mix(hv, vec4(tfa * uTfMaxAlphaInv), uLinked);
    vec4 hd = uHdMean;
#ifdef HD_TEXTURE
    vec3 ne = uWorldToEye * n;
    if (hasNormal && dot(ne.xy, ne.xy) > 1e-6) {
        float theta = atan(ne.x, ne.y);  // from +y towards +x
        hd = texture(uHd, theta * 0.15915494309189535);
    }
#endif
    vec4 hp = vec4(1.0);
#ifdef FOCUS
    hp = vec4(focusWeight(0, pw), focusWeight(1, pw), focusWeight(2, pw), focusWeight(3, pw));
#endif
    // Edge term capped at 16 (kSeedEdgeCap, see CpuReference.cpp).
    vec4 edge = min(vec4(16.0), guardedPow(vec4(gm) * uGradScale, uHaloAlpha) *
                                guardedPow(vec4(1.0 - ndv), uHaloBeta));
    return clamp(hv * hd * hp * edge, 0.0, 1.0) * uActive;
}
#endif

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    vec4 I = texelFetch(uColorIn, px, 0);
    vec4 S = vec4(0.0);
    vec2 ndc = gl_FragCoord.xy / uViewport * 2.0 - 1.0;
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
    if (ka > kb || I.a >= uTermination) {
        oColor = I;
        oSeed = vec4(0.0);
        return;
    }
    vec3 dWorld = mat3(uEyeToWorld) * d;
    vec3 oWorld = (uEyeToWorld * vec4(o, 1.0)).xyz;
    float expo = (uStep / c) / uUnit;
#if OCC_MASK != 0
    vec4 occ[4];
    vec4 acc = texelFetch(uAcc, px, 0);
    for (int j = 0; j < 4; ++j) occ[j] = ((OCC_MASK >> j) & 1) != 0 ? mapProfile(j, acc[j]) : vec4(0.0);
#endif
    for (int k = ka; k <= kb; ++k) {
        float t = (uDmin + (float(k) + 0.5) * uStep - d0) / c;
        vec3 p = ot + t * dt;
        float f = texture(uVolume, p).r;
        vec4 tf = texture(uTF, (f * 4095.0 + 0.5) / 4096.0);
        float a = 1.0 - pow(1.0 - clamp(tf.a, 0.0, 1.0), expo);
        vec3 g = uAxes * gradientAt(p);
        float gm = length(g);
        bool hasNormal = gm > 1e-6;
        vec3 n = hasNormal ? -g / gm : vec3(0.0);
        vec3 rgb = tf.rgb;
#ifdef SHADING
        if (hasNormal) {
            float ndl = abs(dot(n, -dWorld));
            rgb = clamp(rgb * (uLight.x + uLight.y * ndl) + vec3(uLight.z * guardedPow(ndl, uLight.w)), 0.0, 1.0);
        }
#endif
#if OCC_MASK != 0
        for (int j = 0; j < 4; ++j)
            if (((OCC_MASK >> j) & 1) != 0) rgb = mix(rgb, occ[j].rgb, occ[j].a);
#endif
        float w = (1.0 - I.a) * a;
        I += vec4(rgb * w, w);
#ifdef HALOS
        S = max(S, seedAt(f, tf.a, g, oWorld + t * dWorld, dWorld));
#if SEED_SUBSTEPS > 1
        // More seed samples within the slice's segment (offsets (i + 0.5) / n - 0.5 of a slice
        // step; the centre is the sample above when n is odd), so thin contours are not missed
        // between slices. The first and last slice of the ray keep to their inner half, inside
        // the clipped segment.
        for (int i = 0; i < SEED_SUBSTEPS; ++i) {
            float off = (float(i) + 0.5) / float(SEED_SUBSTEPS) - 0.5;
            if (abs(off) < 1e-6 || (k == kFirst && off < 0.0) || (k == kLast && off > 0.0)) continue;
            float ts = t + off * uStep / c;
            vec3 ps = ot + ts * dt;
            float fs = texture(uVolume, ps).r;
            float tfs = texture(uTF, (fs * 4095.0 + 0.5) / 4096.0).a;
            S = max(S, seedAt(fs, tfs, uAxes * gradientAt(ps), oWorld + ts * dWorld, dWorld));
        }
#endif
#endif
        if (I.a >= uTermination) break;
    }
    oColor = I;
    oSeed = S;
}
