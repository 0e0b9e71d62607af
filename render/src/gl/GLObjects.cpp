#include "gl/GLObjects.h"

#include "halo/Error.h"

namespace halo::gl {

void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
void deleteProgram(GLuint id) { glDeleteProgram(id); }
void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
void deleteQuery(GLuint id) { glDeleteQueries(1, &id); }

Texture createTexture(GLenum target) {
    GLuint id = 0;
    glCreateTextures(target, 1, &id);
    if (!id) throw RenderError("cannot create a texture");
    return Texture(id);
}

Framebuffer createFramebuffer() {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    if (!id) throw RenderError("cannot create a framebuffer");
    return Framebuffer(id);
}

VertexArray createVertexArray() {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    if (!id) throw RenderError("cannot create a vertex array");
    return VertexArray(id);
}

RenderTarget createRenderTarget(int w, int h, GLenum internalFormat) {
    RenderTarget t;
    t.width = w;
    t.height = h;
    t.tex = createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(t.tex.id(), 1, internalFormat, w, h);
    glTextureParameteri(t.tex.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t.tex.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(t.tex.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t.tex.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    t.fbo = createFramebuffer();
    glNamedFramebufferTexture(t.fbo.id(), GL_COLOR_ATTACHMENT0, t.tex.id(), 0);
    const GLenum st = glCheckNamedFramebufferStatus(t.fbo.id(), GL_DRAW_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE)
        throw RenderError("render target " + std::to_string(w) + "x" + std::to_string(h) +
                          " is incomplete (status 0x" + std::to_string(st) + ")");
    checkError("creating a render target");
    return t;
}

FramebufferGuard::FramebufferGuard() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
    glGetIntegerv(GL_VIEWPORT, viewport_);
}

FramebufferGuard::~FramebufferGuard() {
    // The caller's framebuffer may have been deleted meanwhile (Qt replaces a widget's
    // framebuffer when it is resized while events run): fall back to the default one.
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, draw_ == 0 || glIsFramebuffer(GLuint(draw_)) ? GLuint(draw_) : 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, read_ == 0 || glIsFramebuffer(GLuint(read_)) ? GLuint(read_) : 0);
    glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
}

void checkError(const char* what) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) return;
    while (glGetError() != GL_NO_ERROR) {}
    if (e == GL_OUT_OF_MEMORY) throw RenderError(std::string("out of GPU memory while ") + what);
    throw RenderError(std::string("OpenGL error 0x") + std::to_string(e) + " while " + what);
}

} // namespace halo::gl
