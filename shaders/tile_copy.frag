// Copies the tiles of a GPU tile list (GpuTileLists::copyTiles, drawn with tiles.vert) from one
// halo image to the framebuffer of another, every layer: what glCopyImageSubData does over the
// runs of a CPU tile set (HaloPasses::copyRects). A fragment pass, not a compute pass of image
// loads and stores: llvmpipe took 2.5 ms a copy that way (demo, 512^2).
#include "halo_images.glsl"
layout(binding = UNIT_FIELD) uniform HALO_IMAGE uFrom;
layout(location = 0) out vec4 oCopy[HALO_GROUPS];
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    for (int g = 0; g < HALO_GROUPS; ++g) oCopy[g] = haloFetch(uFrom, px, g);
}
