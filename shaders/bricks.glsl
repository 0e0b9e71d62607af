// Reading a volume held as several textures (VolumeTextures.h, VolumePartition): with
// VOLUME_BRICKS (their count, 2 or more) the values, gradients, colours, labels and the solid
// labels' field are each split into bricks along index axis BRICK_AXIS; brick b holds the voxels
// uBrickStart[b] .. uBrickStart[b] + uBrickSize[b] - 1 of that axis and shares its last voxel with
// brick b + 1. A read at the continuous voxel coordinate u goes to the last brick starting at or
// before u, which holds both voxels a trilinear read between floor(u) and floor(u) + 1 mixes, so
// the bricks join without a seam. Brick 0 is the texture on the plain unit (UNIT_VOLUME, ...),
// the others are arrays on the units from UNIT_VOLUME_BRICKS, ... (VolumeTextures::brickUnits).
// Without VOLUME_BRICKS the reads are the plain texture reads. Included by slab_frame.glsl after
// uVolume, uGradient and uVolumeDims; the colour volume's and the labels' reads are in
// slab_colors.glsl and slab_labels.glsl, with their samplers.
#ifdef VOLUME_BRICKS
uniform float uBrickStart[VOLUME_BRICKS];
uniform float uBrickSize[VOLUME_BRICKS];
layout(binding = UNIT_VOLUME_BRICKS) uniform sampler3D uVolumeBricks[VOLUME_BRICKS - 1];
#ifdef GRADIENT_TEXTURE
layout(binding = UNIT_GRADIENT_BRICKS) uniform sampler3D uGradientBricks[VOLUME_BRICKS - 1];
#endif
// r = the read at brick coordinate q of texture `first` or, for brick b > 0, of bricks[b - 1]
// (an array of samplers is indexed by a constant here, so each brick is tried in turn); swz: the
// channels read.
#define BRICK_TEXTURE(r, first, bricks, q, b, swz)          \
    r = texture(first, q).swz;                              \
    for (int c = 1; c < VOLUME_BRICKS; ++c)                 \
        if (c == b) r = texture(bricks[c - 1], q).swz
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
    float r;
    BRICK_TEXTURE(r, uVolume, uVolumeBricks, q, b, r);
    return r;
}
#ifdef GRADIENT_TEXTURE
// g: a coordinate of the gradient texture (one ghost voxel on every side); a gradient brick
// holds its voxels and one beyond at each end (the ghosts, or its neighbours' voxels).
vec3 gradientRead(vec3 g) {
    int b;
    vec3 q = inBrick(g, uVolumeDims[BRICK_AXIS] + 2.0, 1.0, b);
    vec3 r;
    BRICK_TEXTURE(r, uGradient, uGradientBricks, q, b, xyz);
    return r;
}
#else
vec3 gradientRead(vec3 g) { return texture(uGradient, g).xyz; }
#endif
#else
float volumeRead(vec3 p) { return texture(uVolume, p).r; }
vec3 gradientRead(vec3 g) { return texture(uGradient, g).xyz; }
#endif
