// The tiles a pass draws (TileRuns.h): one point a tile at its centre, in normalised device
// coordinates, drawn kGenerationTile pixels wide (glPointSize). Passes use gl_FragCoord for
// their pixel, as with fullscreen.vert.
layout(location = 0) in vec2 aPosition;
void main() {
    gl_Position = vec4(aPosition, 0.0, 1.0);
}
