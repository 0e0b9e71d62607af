#pragma once
// Every place the renderer makes the CPU wait for the GPU: glFinish, a buffer or texture read
// back, a query's result. Each goes through here and is counted, so a frame's waits can be
// reported (FrameStats::waits) and bounded by a test: on a GPU each one drains its queue, the
// classic way to lose its speed (docs/halo-pipeline.md, "Tile lists on the GPU").
#include "gl/GLObjects.h"

namespace halo::gl {

class Waits {
public:
    /// Waits for all GL work so far.
    void finish() {
        ++count_;
        glFinish();
    }
    /// Reads `size` bytes of buffer `buf` from `offset` into `data`.
    void readBuffer(GLuint buf, GLintptr offset, GLsizeiptr size, void* data) {
        ++count_;
        glGetNamedBufferSubData(buf, offset, size, data);
    }
    /// Reads level 0 of texture `tex` as `format`/`type` into `data` (`size` bytes).
    void readTexture(GLuint tex, GLenum format, GLenum type, GLsizei size, void* data) {
        ++count_;
        glGetTextureImage(tex, 0, format, type, size, data);
    }
    /// The results of `n` queries, waited for together: one wait (read after a finish, they
    /// are ready).
    void queryResults(const GLuint* queries, int n, GLuint* out) {
        if (n <= 0) return;
        ++count_;
        for (int i = 0; i < n; ++i) glGetQueryObjectuiv(queries[i], GL_QUERY_RESULT, &out[i]);
    }
    /// Waits since the renderer was made.
    long long count() const { return count_; }

private:
    long long count_ = 0;
};

} // namespace halo::gl
