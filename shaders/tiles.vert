// The tiles a limited halo generation redraws: two triangles a rectangle, in normalised device
// coordinates (HaloPasses builds them from the dirty tiles). Passes use gl_FragCoord for their
// pixel, as with fullscreen.vert.
layout(location = 0) in vec2 aPosition;
void main() {
    gl_Position = vec4(aPosition, 0.0, 1.0);
}
