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
#else
float sampleValue(vec3 p) { return volumeRead(p); }
vec3 gradientTexel(vec3 p) { return gradientRead((p * uVolumeDims + 1.0) / (uVolumeDims + 2.0)); }
#endif
