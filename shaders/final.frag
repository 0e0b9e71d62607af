// Final pass: the frame's colour over the background (or kept transparent), premultiplied.
layout(binding = UNIT_COLOR) uniform sampler2D uColor;
uniform vec4 uBackground;  // premultiplied; zero for a transparent background
uniform ivec2 uOffset;     // where the frame's pixel (0,0) lies in the target
layout(location = 0) out vec4 oColor;
void main() {
    vec4 I = texelFetch(uColor, ivec2(gl_FragCoord.xy) - uOffset, 0);
    oColor = I + (1.0 - I.a) * uBackground;
}
