#include "pipeline/TileRuns.h"

#include "halo/GlBindings.h"
#include "pipeline/GpuTileLists.h"

#include <algorithm>

namespace halo::pipeline {

std::vector<std::uint8_t> dilateTiles(const std::vector<std::uint8_t>& mask, int tilesX, int tilesY, int grow) {
    // Along each row: the distance to the last marked tile seen from either side.
    std::vector<std::uint8_t> rows(mask.size(), 0), out(mask.size(), 0);
    for (int y = 0; y < tilesY; ++y) {
        const std::size_t row = std::size_t(y) * tilesX;
        for (int x = 0, last = -1 - grow; x < tilesX; ++x) {
            if (mask[row + x]) last = x;
            rows[row + x] = x - last <= grow;
        }
        for (int x = tilesX - 1, next = tilesX + grow; x >= 0; --x) {
            if (mask[row + x]) next = x;
            rows[row + x] = rows[row + x] || next - x <= grow;
        }
    }
    for (int x = 0; x < tilesX; ++x) {
        for (int y = 0, last = -1 - grow; y < tilesY; ++y) {
            if (rows[std::size_t(y) * tilesX + x]) last = y;
            out[std::size_t(y) * tilesX + x] = y - last <= grow;
        }
        for (int y = tilesY - 1, next = tilesY + grow; y >= 0; --y) {
            if (rows[std::size_t(y) * tilesX + x]) next = y;
            out[std::size_t(y) * tilesX + x] = out[std::size_t(y) * tilesX + x] || next - y <= grow;
        }
    }
    return out;
}

TileSet tileRuns(const std::vector<std::uint8_t>& mask, int tilesX, int tilesY, int width, int height) {
    TileSet set;
    set.paddedWidth = tilesX * kGenerationTile;
    set.paddedHeight = tilesY * kGenerationTile;
    const double px = 2.0 / set.paddedWidth, py = 2.0 / set.paddedHeight, half = 0.5 * kGenerationTile;
    const double sx = 2.0 / width, sy = 2.0 / height;
    for (int y = 0; y < tilesY; ++y)
        for (int x = 0; x < tilesX;) {
            if (!mask[std::size_t(y) * tilesX + x]) { ++x; continue; }
            int e = x;
            for (; e < tilesX && mask[std::size_t(y) * tilesX + e]; ++e) {
                set.points.push_back(float((e * kGenerationTile + half) * px - 1.0));
                set.points.push_back(float((y * kGenerationTile + half) * py - 1.0));
            }
            set.tiles += e - x;
            const ScreenRect r{x * kGenerationTile, y * kGenerationTile, std::min(width, e * kGenerationTile),
                               std::min(height, (y + 1) * kGenerationTile)};
            const float x0 = float(r.x0 * sx - 1.0), x1 = float(r.x1 * sx - 1.0);
            const float y0 = float(r.y0 * sy - 1.0), y1 = float(r.y1 * sy - 1.0);
            set.triangles.insert(set.triangles.end(), {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1});
            set.rects.push_back(r);
            x = e;
        }
    return set;
}

void TileDraw::useList(const GpuTileLists& lists, int list, int paddedWidth, int paddedHeight) {
    lists_ = &lists;
    list_ = list;
    points_ = true;  // GpuTileLists::supported
    paddedWidth_ = paddedWidth > 0 ? paddedWidth : lists.paddedWidth();
    paddedHeight_ = paddedHeight > 0 ? paddedHeight : lists.paddedHeight();
}

void TileDraw::upload(const TileSet& set) {
    lists_ = nullptr;
    if (!vao_) {
        vao_ = gl::createVertexArray();
        GLuint b = 0;
        glCreateBuffers(1, &b);
        vbo_ = gl::Buffer(b);
        glVertexArrayVertexBuffer(vao_.id(), 0, vbo_.id(), 0, 2 * sizeof(float));
        glEnableVertexArrayAttrib(vao_.id(), 0);
        glVertexArrayAttribFormat(vao_.id(), 0, 2, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(vao_.id(), 0, 0);
    }
    if (maxPoint_ < 0) {
        GLfloat sizes[2] = {1, 1};
        glGetFloatv(GL_POINT_SIZE_RANGE, sizes);
        glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxView_);
        maxPoint_ = sizes[1];
    }
    points_ = maxPoint_ >= float(kGenerationTile) && set.paddedWidth <= maxView_[0] && set.paddedHeight <= maxView_[1];
    const std::vector<float>& v = points_ ? set.points : set.triangles;
    glNamedBufferData(vbo_.id(), GLsizeiptr(v.size() * sizeof(float)), v.data(), GL_STREAM_DRAW);
    count_ = int(v.size() / 2);
    paddedWidth_ = set.paddedWidth;
    paddedHeight_ = set.paddedHeight;
}

void TileDraw::draw(GLuint prog, GLuint restore) const {
    GLint view[4] = {0, 0, 0, 0};
    glGetIntegerv(GL_VIEWPORT, view);
    const bool widen = points_ && (view[0] != 0 || view[1] != 0 || view[2] != paddedWidth_ || view[3] != paddedHeight_);
    if (widen) glViewport(0, 0, paddedWidth_, paddedHeight_);
    if (points_) glPointSize(float(kGenerationTile));
    glUseProgram(prog);
    if (lists_) {
        lists_->drawPoints(list_);
    } else {
        glBindVertexArray(vao_.id());
        glDrawArrays(points_ ? GL_POINTS : GL_TRIANGLES, 0, GLsizei(count_));
    }
    glBindVertexArray(restore);
    if (widen) glViewport(view[0], view[1], view[2], view[3]);
}

} // namespace halo::pipeline
