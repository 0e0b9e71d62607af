// Cuts (slab.frag; CUT_FADE with CUT_PLANES, the number of clip planes: a constant, so the loop over
// them unrolls): the seeds fade out towards the cut surfaces; without it the cut weight is 1.
#ifdef CUT_FADE
uniform vec3 uCutLo;       // the crop box (texture coordinates; the whole box unless cropped)
uniform vec3 uCutHi;
uniform vec3 uExtent;      // the volume's box, mm
uniform vec4 uPlanes[MAX_CLIP_PLANES];  // eye space: kept where dot(xyz, p) <= w; CUT_PLANES of them
uniform float uCutFadeInv; // 1 / the fade distance, mm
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
