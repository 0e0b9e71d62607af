// Colour volumes (slab.frag, VOLUME_COLORS): a volume with colours of its own (an RGB scan, a
// coloured segmentation) shows them in place of the transfer function's; the opacity stays the
// transfer function's.
#ifdef VOLUME_COLORS
layout(binding = UNIT_COLOR_VOLUME) uniform sampler3D uColorVolume;  // the volume's own colours, RGB8
#ifdef VOLUME_BRICKS
layout(binding = UNIT_COLOR_BRICKS) uniform sampler3D uColorBricks[VOLUME_BRICKS - 1];  // bricks.glsl
vec3 colorRead(vec3 p) {
    int b;
    vec3 q = inBrick(p, uVolumeDims[BRICK_AXIS], 0.0, b);
    vec3 r;
    BRICK_TEXTURE(r, uColorVolume, uColorBricks, q, b, rgb);
    return r;
}
#else
vec3 colorRead(vec3 p) { return texture(uColorVolume, p).rgb; }
#endif
void volumeColor(vec3 p, inout vec4 tf) { tf.rgb = colorRead(p); }
#else
void volumeColor(vec3 p, inout vec4 tf) {}
#endif
