// H0 = |grad S| per channel (Section 3.2), scaled so a hard 0 -> 1 seed edge gives 1; edge
// pixels replicate. See generateHaloFieldCpu in render/src/CpuReference.cpp.
// At half resolution (uSeedScale 2) the seed image is first reduced by the max of each 2x2.
layout(binding = 0) uniform sampler2D uSeed;
uniform int uSeedScale;
layout(location = 0) out vec4 oField;

vec4 seedAt(ivec2 q, ivec2 hi) {
    q = clamp(q, ivec2(0), hi);
    if (uSeedScale == 1) return texelFetch(uSeed, q, 0);
    ivec2 full = textureSize(uSeed, 0) - 1;
    ivec2 b = q * 2;
    return max(max(texelFetch(uSeed, min(b, full), 0), texelFetch(uSeed, min(b + ivec2(1, 0), full), 0)),
               max(texelFetch(uSeed, min(b + ivec2(0, 1), full), 0), texelFetch(uSeed, min(b + ivec2(1, 1), full), 0)));
}

void main() {
    ivec2 px = ivec2(gl_FragCoord.xy);
    ivec2 hi = (textureSize(uSeed, 0) + uSeedScale - 1) / uSeedScale - 1;
    vec4 gx = seedAt(px + ivec2(1, 0), hi) - seedAt(px - ivec2(1, 0), hi);
    vec4 gy = seedAt(px + ivec2(0, 1), hi) - seedAt(px - ivec2(0, 1), hi);
    oField = clamp(sqrt(gx * gx + gy * gy), 0.0, 1.0);
}
