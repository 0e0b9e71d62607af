#pragma once
// What every pass of a frame shares: the shader library, the vertex array of the full-screen
// triangle, the frame's viewport and the scissor rectangle the volume and its halos cover, and
// the count of draw calls.
#include "gl/GLObjects.h"
#include "gl/ShaderLibrary.h"
#include "gl/Waits.h"
#include "halo/StageTimes.h"

#include <chrono>

namespace halo::pipeline {

/// A pixel rectangle [x0, x1) x [y0, y1).
struct ScreenRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    int width() const { return x1 > x0 ? x1 - x0 : 0; }
    int height() const { return y1 > y0 ? y1 - y0 : 0; }
};

class PassContext {
public:
    gl::ShaderLibrary shaders;
    gl::VertexArray vao;
    int passes = 0;   ///< draw calls since the frame began
    int width = 0, height = 0;
    ScreenRect rect;  ///< where the frame's passes draw (the scissor)
    StageTimes* timing = nullptr;  ///< set: every stage ends with glFinish and adds its time here
    gl::Waits waits;  ///< every CPU wait for the GPU goes through here, counted
    gl::Sampler spreadSampler;  ///< linear, zero border: fractional spreading steps (HaloPasses::generate)

    /// Ends a stage: with `timing`, waits for the GPU and adds the time since the last mark to
    /// the stage's member.
    void mark(double StageTimes::*stage) {
        if (!timing) return;
        waits.finish();
        const auto now = std::chrono::steady_clock::now();
        timing->*stage += std::chrono::duration<double, std::milli>(now - last_).count();
        last_ = now;
    }
    void startTiming(StageTimes* t) {
        timing = t;
        last_ = std::chrono::steady_clock::now();
    }

    /// The fixed-function state of a pass over the frame: its viewport, no blending or depth
    /// test, scissored to `rect`.
    void frameState() const {
        glBindVertexArray(vao.id());
        glViewport(0, 0, width, height);
        glDisable(GL_BLEND);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_SCISSOR_TEST);
        glScissor(rect.x0, rect.y0, rect.width(), rect.height());
    }
    /// One full-screen triangle with `prog`.
    void draw(GLuint prog) {
        glUseProgram(prog);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        ++passes;
    }

private:
    std::chrono::steady_clock::time_point last_;
};

} // namespace halo::pipeline
