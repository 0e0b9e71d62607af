// Supersampled frames (RenderOptions::supersample): each pixel the mean of its uFactor x uFactor
// block of the frame. The frame is premultiplied, so the plain mean is the right one for colour
// and alpha alike: a transparent export's edges keep their colour and coverage.
layout(binding = UNIT_COLOR) uniform sampler2D uColor;
uniform int uFactor;
layout(location = 0) out vec4 oColor;
void main() {
    const ivec2 p = ivec2(gl_FragCoord.xy) * uFactor;
    vec4 sum = vec4(0.0);
    for (int y = 0; y < uFactor; ++y)
        for (int x = 0; x < uFactor; ++x) sum += texelFetch(uColor, p + ivec2(x, y), 0);
    oColor = sum / float(uFactor * uFactor);
}
