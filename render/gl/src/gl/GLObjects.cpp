#include "gl/GLObjects.h"

#include "halo/Error.h"

#include <cstdio>
#include <vector>

namespace halo::gl {

std::string hex(GLenum value) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04X", unsigned(value));
    return buf;
}

void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
void deleteProgram(GLuint id) { glDeleteProgram(id); }
void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
void deleteQuery(GLuint id) { glDeleteQueries(1, &id); }
void deleteSampler(GLuint id) { glDeleteSamplers(1, &id); }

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

namespace {
// Nearest or linear filtering within an image, clamped at its edges.
void setFilterClamp2D(const Texture& t, bool linear) {
    const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, filter);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, filter);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}
} // namespace

Texture createTexture2D(int w, int h, GLenum internalFormat, bool linear) {
    Texture t = createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(t.id(), 1, internalFormat, w, h);
    setFilterClamp2D(t, linear);
    return t;
}

Texture createTexture2DArray(int w, int h, int layers, GLenum internalFormat, bool linear) {
    Texture t = createTexture(GL_TEXTURE_2D_ARRAY);
    glTextureStorage3D(t.id(), 1, internalFormat, w, h, layers);
    setFilterClamp2D(t, linear);
    return t;
}

Texture createLut1DArray(int n, int layers, bool repeat) {
    Texture t = createTexture(GL_TEXTURE_1D_ARRAY);
    glTextureStorage2D(t.id(), 1, GL_RGBA32F, n, layers);
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    return t;
}

Texture createLut1D(int n, bool repeat) {
    Texture t = createTexture(GL_TEXTURE_1D);
    glTextureStorage1D(t.id(), 1, GL_RGBA32F, n);
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    return t;
}

Sampler createLinearZeroBorderSampler() {
    GLuint id = 0;
    glCreateSamplers(1, &id);
    if (!id) throw RenderError("cannot create a sampler");
    glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glSamplerParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float zero[4] = {0, 0, 0, 0};
    glSamplerParameterfv(id, GL_TEXTURE_BORDER_COLOR, zero);
    return Sampler(id);
}

void setLinearClamp3D(const Texture& t) {
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(t.id(), w, GL_CLAMP_TO_EDGE);
}

Framebuffer createFramebuffer(const std::vector<Attachment>& attachments) {
    Framebuffer f = createFramebuffer();
    std::vector<GLenum> bufs;
    for (const Attachment& a : attachments) {
        const GLenum attachment = GLenum(GL_COLOR_ATTACHMENT0 + bufs.size());
        if (a.layer < 0) glNamedFramebufferTexture(f.id(), attachment, a.texture, 0);
        else glNamedFramebufferTextureLayer(f.id(), attachment, a.texture, 0, a.layer);
        bufs.push_back(attachment);
    }
    glNamedFramebufferDrawBuffers(f.id(), GLsizei(bufs.size()), bufs.data());
    const GLenum st = glCheckNamedFramebufferStatus(f.id(), GL_DRAW_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE) throw RenderError("framebuffer incomplete (status " + hex(st) + ")");
    return f;
}

Framebuffer createFramebuffer(std::initializer_list<GLuint> textures) {
    std::vector<Attachment> a;
    for (GLuint t : textures) a.emplace_back(t);
    return createFramebuffer(a);
}

void appendLayers(std::vector<Attachment>& to, GLuint arrayTexture, int layers) {
    for (int l = 0; l < layers; ++l) to.emplace_back(arrayTexture, l);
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
    throw RenderError("OpenGL error " + hex(e) + " while " + what);
}

} // namespace halo::gl
