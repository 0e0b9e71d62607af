// Reading a volume held as several textures (VolumeTextures.h, VolumePartition): with
// VOLUME_BRICKS (their count, 2 or more) the values, gradients, colours, labels and the solid
// labels' field are each split into bricks along index axis BRICK_AXIS; brick b holds the voxels
// uBrickStart[b] .. uBrickStart[b] + uBrickSize[b] - 1 of that axis and shares its last voxel with
// brick b + 1. A read at the continuous voxel coordinate u goes to the last brick starting at or
// before u, which holds both voxels a trilinear read between floor(u) and floor(u) + 1 mixes, so
// the bricks join without a seam. Brick 0 is the texture on the plain unit (UNIT_VOLUME, ...),
// the others are arrays on the units from UNIT_VOLUME_BRICKS, ... (VolumeTextures::brickUnits).
// Without VOLUME_BRICKS the reads are the plain texture reads. Included by slab.frag after its
// samplers' declarations.
#ifdef VOLUME_BRICKS
uniform float uBrickStart[VOLUME_BRICKS];
uniform float uBrickSize[VOLUME_BRICKS];
layout(binding = UNIT_VOLUME_BRICKS) uniform sampler3D uVolumeBricks[VOLUME_BRICKS - 1];
#ifdef GRADIENT_TEXTURE
layout(binding = UNIT_GRADIENT_BRICKS) uniform sampler3D uGradientBricks[VOLUME_BRICKS - 1];
#endif
#ifdef VOLUME_COLORS
layout(binding = UNIT_COLOR_BRICKS) uniform sampler3D uColorBricks[VOLUME_BRICKS - 1];
#endif
#ifdef LABELS
layout(binding = UNIT_LABEL_BRICKS) uniform usampler3D uLabelBricks[VOLUME_BRICKS - 1];
#endif
#if defined(LABELS) && defined(LABEL_SOLID)
layout(binding = UNIT_SOLID_BRICKS) uniform sampler3D uSolidBricks[VOLUME_BRICKS - 1];
#endif
// The brick that reads voxel coordinate u (BRICK_AXIS, voxel centres at whole numbers).
int brickAt(float u) {
    int b = 0;
    for (int c = 1; c < VOLUME_BRICKS; ++c)
        if (u >= uBrickStart[c]) b = c;
    return b;
}
// Texture coordinate p of the whole volume (a texture of n texels along the axis, `ghost` of
// them before voxel 0) as the coordinate in its brick; b receives the brick.
vec3 inBrick(vec3 p, float n, float ghost, out int b) {
    float u = p[BRICK_AXIS] * n - 0.5;  // texel coordinate in the whole texture
    b = brickAt(u - ghost);
    vec3 q = p;
    q[BRICK_AXIS] = (u - uBrickStart[b] + 0.5) / (uBrickSize[b] + 2.0 * ghost);
    return q;
}
float volumeRead(vec3 p) {
    int b;
    vec3 q = inBrick(p, uVolumeDims[BRICK_AXIS], 0.0, b);
    float r = texture(uVolume, q).r;
    for (int c = 1; c < VOLUME_BRICKS; ++c)
        if (c == b) r = texture(uVolumeBricks[c - 1], q).r;
    return r;
}
#ifdef GRADIENT_TEXTURE
// g: a coordinate of the gradient texture (one ghost voxel on every side); a gradient brick
// holds its voxels and one beyond at each end (the ghosts, or its neighbours' voxels).
vec3 gradientRead(vec3 g) {
    int b;
    vec3 q = inBrick(g, uVolumeDims[BRICK_AXIS] + 2.0, 1.0, b);
    vec3 r = texture(uGradient, q).xyz;
    for (int c = 1; c < VOLUME_BRICKS; ++c)
        if (c == b) r = texture(uGradientBricks[c - 1], q).xyz;
    return r;
}
#endif
#ifdef VOLUME_COLORS
vec3 colorRead(vec3 p) {
    int b;
    vec3 q = inBrick(p, uVolumeDims[BRICK_AXIS], 0.0, b);
    vec3 r = texture(uColorVolume, q).rgb;
    for (int c = 1; c < VOLUME_BRICKS; ++c)
        if (c == b) r = texture(uColorBricks[c - 1], q).rgb;
    return r;
}
#endif
#ifdef LABELS
// The label index of voxel i (inside the volume).
uint labelFetch(ivec3 i) {
    int b = brickAt(float(i[BRICK_AXIS]));
    i[BRICK_AXIS] -= int(uBrickStart[b]);
    uint r = texelFetch(uLabels, i, 0).r;
    for (int c = 1; c < VOLUME_BRICKS; ++c)
        if (c == b) r = texelFetch(uLabelBricks[c - 1], i, 0).r;
    return r;
}
#endif
#if defined(LABELS) && defined(LABEL_SOLID)
float solidRead(vec3 p) {
    int b;
    vec3 q = inBrick(p, uVolumeDims[BRICK_AXIS], 0.0, b);
    float r = texture(uSolidField, q).r;
    for (int c = 1; c < VOLUME_BRICKS; ++c)
        if (c == b) r = texture(uSolidBricks[c - 1], q).r;
    return r;
}
#endif
#else
float volumeRead(vec3 p) { return texture(uVolume, p).r; }
vec3 gradientRead(vec3 g) { return texture(uGradient, g).xyz; }
#ifdef VOLUME_COLORS
vec3 colorRead(vec3 p) { return texture(uColorVolume, p).rgb; }
#endif
#ifdef LABELS
uint labelFetch(ivec3 i) { return texelFetch(uLabels, i, 0).r; }
#endif
#if defined(LABELS) && defined(LABEL_SOLID)
float solidRead(vec3 p) { return texture(uSolidField, p).r; }
#endif
#endif
