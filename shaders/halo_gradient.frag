// H0 = |grad S| per channel (Section 3.2), scaled so a hard 0 -> 1 seed edge gives 1; edge
// pixels replicate. See generateHaloFieldCpu in render/src/CpuReference.cpp.
layout(binding = 0) uniform sampler2D uSeed;
layout(location = 0) out vec4 oField;
void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    ivec2 hi = textureSize(uSeed, 0) - 1;
    vec4 gx = texelFetch(uSeed, clamp(px + ivec2(1, 0), ivec2(0), hi), 0) - texelFetch(uSeed, clamp(px - ivec2(1, 0), ivec2(0), hi), 0);
    vec4 gy = texelFetch(uSeed, clamp(px + ivec2(0, 1), ivec2(0), hi), 0) - texelFetch(uSeed, clamp(px - ivec2(0, 1), ivec2(0), hi), 0);
    oField = clamp(sqrt(gx * gx + gy * gy), 0.0, 1.0);
}
