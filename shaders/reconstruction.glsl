// Reading the volume between voxels (RenderSettings::reconstruction; the CPU reference's Sampler
// in render/core/src/CpuReference.cpp computes the same in double precision). Included by
// slab_frame.glsl after uVolumeDims and bricks.glsl (volumeRead, gradientRead).
// Trilinear by default. With CUBIC_AXIS (an index axis, the one of the largest spacing):
// Catmull-Rom along it through the four nearest slices, each read bilinearly across it at its
// centre (a texture coordinate on the slice's centre, so GL_LINEAR mixes nothing along the
// axis), clamped to the edge slices and the result to [0, 1]. C1 across the slices, where
// trilinear creases: the terraces of thick slices go.
#ifdef CUBIC_AXIS
vec4 catmullRomWeights(float t) {
    float t2 = t * t, t3 = t2 * t;
    return vec4(-0.5 * t3 + t2 - 0.5 * t, 1.5 * t3 - 2.5 * t2 + 1.0, -1.5 * t3 + 2.0 * t2 + 0.5 * t, 0.5 * t3 - 0.5 * t2);
}
// The four slices' coordinates along the axis of a texture of n texels there, into q, with
// their weights.
vec4 cubicTaps(float x, float n, out vec4 q) {
    float u = x * n - 0.5;
    float i0 = floor(u);
    for (int c = 0; c < 4; ++c) q[c] = (clamp(i0 - 1.0 + float(c), 0.0, n - 1.0) + 0.5) / n;
    return catmullRomWeights(u - i0);
}
float sampleValue(vec3 p) {
    vec4 q;
    vec4 w = cubicTaps(p[CUBIC_AXIS], uVolumeDims[CUBIC_AXIS], q);
    float r = 0.0;
    for (int c = 0; c < 4; ++c) {
        vec3 pc = p;
        pc[CUBIC_AXIS] = q[c];
        r += w[c] * volumeRead(pc);
    }
    return clamp(r, 0.0, 1.0);
}
#ifdef GRADIENT_TEXTURE
// The gradient texture (one ghost voxel on every side) read as the values are.
vec3 gradientTexel(vec3 p) {
    vec3 g = (p * uVolumeDims + 1.0) / (uVolumeDims + 2.0);
    vec4 q;
    vec4 w = cubicTaps(g[CUBIC_AXIS], uVolumeDims[CUBIC_AXIS] + 2.0, q);
    vec3 r = vec3(0.0);
    for (int c = 0; c < 4; ++c) {
        vec3 gc = g;
        gc[CUBIC_AXIS] = q[c];
        r += w[c] * gradientRead(gc);
    }
    return r;
}
#endif
#elif defined(SMOOTH_RECONSTRUCTION)
// The uniform cubic B-spline along every axis (RenderSettings::reconstruction smooth): C2, and
// its weights are never negative, so each axis's four taps fold into two linear reads (Sigg and
// Hadwiger's trick): 8 trilinear reads. Catmull-Rom interpolates the slices and keeps what they
// alias (thin lines at the slice spacing on a skull inclined to them), and trilinear creases at
// every voxel plane (rings where a surface faces the viewer along an index axis); the B-spline
// damps both, smoothing by about half a voxel. Taps beyond the edge read the edge texels
// (clamp to edge), as the CPU reference's clamped indices. For a texture of n texels per axis,
// the two reads' coordinates into h0, h1 and their weights into g (g.x + g.y = 1 per axis).
void bsplineReads(vec3 x, vec3 n, out vec3 h0, out vec3 h1, out vec3 g0) {
    vec3 u = x * n - 0.5;
    vec3 i0 = floor(u), t = u - i0, s = 1.0 - t, t2 = t * t, t3 = t2 * t;
    vec3 w0 = s * s * s / 6.0, w1 = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0;
    vec3 w3 = t3 / 6.0, w2 = 1.0 - w0 - w1 - w3;
    g0 = w0 + w1;
    h0 = (i0 - 1.0 + w1 / g0 + 0.5) / n;
    h1 = (i0 + 1.0 + w3 / (w2 + w3) + 0.5) / n;
}
#define BSPLINE_READ(r_, read_, x_, n_)                                                     \
    {                                                                                      \
        vec3 h0, h1, g0;                                                                   \
        bsplineReads(x_, n_, h0, h1, g0);                                                  \
        vec3 g1 = 1.0 - g0;                                                                \
        r_ = g0.z * (g0.y * (g0.x * read_(vec3(h0.x, h0.y, h0.z)) + g1.x * read_(vec3(h1.x, h0.y, h0.z))) +  \
                    g1.y * (g0.x * read_(vec3(h0.x, h1.y, h0.z)) + g1.x * read_(vec3(h1.x, h1.y, h0.z)))) + \
            g1.z * (g0.y * (g0.x * read_(vec3(h0.x, h0.y, h1.z)) + g1.x * read_(vec3(h1.x, h0.y, h1.z))) +  \
                    g1.y * (g0.x * read_(vec3(h0.x, h1.y, h1.z)) + g1.x * read_(vec3(h1.x, h1.y, h1.z)))); \
    }
float sampleValue(vec3 p) {
    float r;
    BSPLINE_READ(r, volumeRead, p, uVolumeDims);
    return r;
}
#ifdef GRADIENT_TEXTURE
// The gradient texture (one ghost voxel on every side) read as the values are.
vec3 gradientTexel(vec3 p) {
    vec3 r;
    BSPLINE_READ(r, gradientRead, (p * uVolumeDims + 1.0) / (uVolumeDims + 2.0), uVolumeDims + 2.0);
    return r;
}
#endif
#else
float sampleValue(vec3 p) { return volumeRead(p); }
vec3 gradientTexel(vec3 p) { return gradientRead((p * uVolumeDims + 1.0) / (uVolumeDims + 2.0)); }
#endif
