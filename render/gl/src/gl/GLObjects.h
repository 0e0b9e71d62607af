#pragma once
// Move-only RAII wrappers for the GL objects the renderer owns, and scoped state guards.
// Include only from .cpp files of render/ (it pulls in the glad loader).
#include <glad/gl.h>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace halo::gl {

/// Owns one GL name; Deleter is a function deleting `n` names.
template <void (*Delete)(GLuint)> class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint id) : id_(id) {}
    ~Handle() { reset(); }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) { reset(); id_ = std::exchange(o.id_, 0); }
        return *this;
    }
    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() { if (id_) Delete(id_); id_ = 0; }

private:
    GLuint id_ = 0;
};

void deleteTexture(GLuint id);
void deleteFramebuffer(GLuint id);
void deleteVertexArray(GLuint id);
void deleteProgram(GLuint id);
void deleteBuffer(GLuint id);
void deleteQuery(GLuint id);
void deleteSampler(GLuint id);

using Texture = Handle<deleteTexture>;
using Framebuffer = Handle<deleteFramebuffer>;
using VertexArray = Handle<deleteVertexArray>;
using Program = Handle<deleteProgram>;
using Buffer = Handle<deleteBuffer>;
using Query = Handle<deleteQuery>;
using Sampler = Handle<deleteSampler>;

Texture createTexture(GLenum target);
Framebuffer createFramebuffer();
VertexArray createVertexArray();

/// A 2D texture of `w` x `h` in `internalFormat`, clamped at the edges, nearest (or linear)
/// filtering: the frame's render targets and halo fields.
Texture createTexture2D(int w, int h, GLenum internalFormat = GL_RGBA32F, bool linear = false);
/// A 2D array texture of `layers` layers of `w` x `h` (the halo images, one layer a group of
/// four halo channels), clamped at the edges, nearest (or linear within a layer).
Texture createTexture2DArray(int w, int h, int layers, GLenum internalFormat = GL_RGBA32F, bool linear = false);
/// A 1D RGBA32F lookup table of `n` entries, linear, repeating (angles) or clamped.
Texture createLut1D(int n, bool repeat);
/// `layers` 1D RGBA32F lookup tables of `n` entries in one array texture (one a halo group).
Texture createLut1DArray(int n, int layers, bool repeat);
/// A sampler object reading linearly between texels and 0 outside the image (border colour 0):
/// the spreading passes' fractional steps (halo_spread.frag), whatever the texture's own state.
Sampler createLinearZeroBorderSampler();
/// Trilinear filtering, clamped at the faces: how volume textures are sampled.
void setLinearClamp3D(const Texture& t);
/// A colour attachment: a texture, or one layer of an array texture.
struct Attachment {
    Attachment(GLuint t, int l = -1) : texture(t), layer(l) {}
    GLuint texture;
    int layer;  ///< -1: the whole texture
};
/// A framebuffer with `attachments` as colour attachments 0, 1, ... all drawn to. Throws
/// RenderError if it is incomplete.
Framebuffer createFramebuffer(const std::vector<Attachment>& attachments);
Framebuffer createFramebuffer(std::initializer_list<GLuint> textures);
/// Appends layers 0 .. layers - 1 of an array texture.
void appendLayers(std::vector<Attachment>& to, GLuint arrayTexture, int layers);

/// Restores the bound draw framebuffer and viewport on scope exit.
class FramebufferGuard {
public:
    FramebufferGuard();
    ~FramebufferGuard();
    FramebufferGuard(const FramebufferGuard&) = delete;
    FramebufferGuard& operator=(const FramebufferGuard&) = delete;

private:
    GLint draw_ = 0, read_ = 0;
    GLint viewport_[4] = {0, 0, 0, 0};
};

/// A GL enum as the headers write it: 0x0505.
std::string hex(GLenum value);
/// Throws RenderError with `what` if glGetError reports anything.
void checkError(const char* what);

} // namespace halo::gl
