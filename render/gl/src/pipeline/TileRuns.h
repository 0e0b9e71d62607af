#pragma once
// Sets of kGenerationTile-pixel tiles drawn instead of the whole frame: the tiles a limited halo
// generation redraws (HaloPasses) and the tiles a chunk's slab pass has samples in (SlabPass).
// A set is drawn as one point sprite a tile (kGenerationTile pixels wide, centred on the tile;
// tiles.vert), which llvmpipe rasterises as a rectangle: two triangles a tile or a run would
// shade the 4x4 blocks their shared diagonal crosses twice, and a run of tiles 8 pixels high is
// almost all diagonal (halo-bench: 15% of a halo frame). The viewport is widened to whole tiles
// for the points, so that a tile cut by the frame's edge keeps its centre inside (a point whose
// centre falls outside is dropped). Where the GL cannot (point size or viewport limits) the runs
// are drawn as two triangles each. The runs as pixel rectangles also serve copies.
#include <cstdint>
#include <vector>

#include "gl/GLObjects.h"
#include "halo/GlBindings.h"
#include "pipeline/PassContext.h"

namespace halo::pipeline {

class GpuTileLists;

struct TileSet {
    std::vector<float> points;      ///< the tiles' centres, normalised over the whole tiles
    std::vector<float> triangles;   ///< the runs, two triangles each, normalised over the frame
    std::vector<ScreenRect> rects;  ///< the runs
    int tiles = 0;
    int paddedWidth = 0, paddedHeight = 0;  ///< the frame in whole tiles
    bool empty() const { return tiles == 0; }
};

/// Tiles marked (1) or not (0), tilesX x tilesY, row by row.
using TileMask = std::vector<std::uint8_t>;

/// Marks in `mask` also the tiles marked in `other` (the same size).
inline void markAlso(TileMask& mask, const TileMask& other) {
    for (std::size_t i = 0; i < mask.size() && i < other.size(); ++i) mask[i] |= other[i];
}

/// The tiles within `grow` tiles (a square) of one marked in `mask` (tilesX x tilesY, row by
/// row), along the rows and then along the columns. Its complement of the complement is the
/// erosion: the tiles whose every neighbour within `grow` is marked (the frame's edge counting
/// as marked).
std::vector<std::uint8_t> dilateTiles(const std::vector<std::uint8_t>& mask, int tilesX, int tilesY, int grow);

/// The runs of the tiles marked in `mask` (tilesX x tilesY, row by row) of a width x height frame.
TileSet tileRuns(const std::vector<std::uint8_t>& mask, int tilesX, int tilesY, int width, int height);

/// A stream vertex buffer of tile points with its vertex array (attribute 0: vec2).
class TileDraw {
public:
    /// Uploads the points of `set` (replacing the last).
    void upload(const TileSet& set);
    /// Draws list `list` of `lists` instead, made on the GPU (indirect; until the next upload).
    /// The points lie over the frame in whole tiles, or over `paddedWidth` x `paddedHeight`
    /// (a reduced field's tiles).
    void useList(const GpuTileLists& lists, int list, int paddedWidth = 0, int paddedHeight = 0);
    /// Draws them with `prog` (whose vertex shader is tiles.vert), then binds `restore` (the
    /// full-screen triangle's vertex array) and the viewport again.
    void draw(GLuint prog, GLuint restore) const;

private:
    const GpuTileLists* lists_ = nullptr;
    int list_ = 0;
    gl::VertexArray vao_;
    gl::Buffer vbo_;
    int count_ = 0;
    bool points_ = true;
    int paddedWidth_ = 0, paddedHeight_ = 0;
    float maxPoint_ = -1;  // the GL's limits, asked once
    GLint maxView_[2] = {0, 0};
};

} // namespace halo::pipeline
