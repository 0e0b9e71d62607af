// Colour volumes (slab.frag, VOLUME_COLORS): a volume with colours of its own (an RGB scan, a
// coloured segmentation) shows them in place of the transfer function's; the opacity stays the
// transfer function's.
#ifdef VOLUME_COLORS
layout(binding = UNIT_COLOR_VOLUME) uniform sampler3D uColorVolume;  // the volume's own colours, RGB8
void volumeColor(vec3 p, inout vec4 tf) { tf.rgb = texture(uColorVolume, p).rgb; }
#else
void volumeColor(vec3 p, inout vec4 tf) {}
#endif
