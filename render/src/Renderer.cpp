// The GL renderer. A frame is a sequence of passes over the viewport rectangle that the volume
// (plus the halo reach) covers:
//   slab pass (M slices: sample, shade, composite, seed) -> [gradient -> N spreading passes ->
//   update (running max, emissive composite)] -> next slab pass ... -> final (background).
// With no active halo there is a single slab pass over all slices and no halo work at all.
// The maths of every pass is mirrored, in double precision, by CpuReference.cpp.
#include "halo/Renderer.h"

#include "halo/Error.h"
#include "halo/FrameSetup.h"
#include "halo/Scene.h"
#include "halo/Volume.h"

#include "gl/GLObjects.h"
#include "gl/ShaderLibrary.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <unordered_map>

#include <glm/gtc/matrix_transform.hpp>

namespace halo {

namespace {

constexpr int kTfSize = 4096, kHvSize = 1024, kHdSize = 3600, kProfileSize = 256;

struct Uniforms {
    GLuint prog;
    GLint loc(const char* n) const { return glGetUniformLocation(prog, n); }
    void i(const char* n, int v) const { glProgramUniform1i(prog, loc(n), v); }
    void i2(const char* n, glm::ivec2 v) const { glProgramUniform2i(prog, loc(n), v.x, v.y); }
    void f(const char* n, double v) const { glProgramUniform1f(prog, loc(n), float(v)); }
    void v2(const char* n, glm::dvec2 v) const { glProgramUniform2f(prog, loc(n), float(v.x), float(v.y)); }
    void v3(const char* n, glm::dvec3 v) const { glProgramUniform3f(prog, loc(n), float(v.x), float(v.y), float(v.z)); }
    void v4(const char* n, glm::dvec4 v) const {
        glProgramUniform4f(prog, loc(n), float(v.x), float(v.y), float(v.z), float(v.w));
    }
    void m3(const char* n, const glm::dmat3& m) const {
        const glm::mat3 fm(m);
        glProgramUniformMatrix3fv(prog, loc(n), 1, GL_FALSE, &fm[0][0]);
    }
    void m4(const char* n, const glm::dmat4& m) const {
        const glm::mat4 fm(m);
        glProgramUniformMatrix4fv(prog, loc(n), 1, GL_FALSE, &fm[0][0]);
    }
};

gl::Texture makeTexture2D(int w, int h, GLenum fmt = GL_RGBA32F) {
    gl::Texture t = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(t.id(), 1, fmt, w, h);
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

gl::Framebuffer makeFbo(std::initializer_list<GLuint> textures) {
    gl::Framebuffer f = gl::createFramebuffer();
    std::vector<GLenum> bufs;
    int n = 0;
    for (GLuint t : textures) {
        glNamedFramebufferTexture(f.id(), GL_COLOR_ATTACHMENT0 + n, t, 0);
        bufs.push_back(GL_COLOR_ATTACHMENT0 + n);
        ++n;
    }
    glNamedFramebufferDrawBuffers(f.id(), n, bufs.data());
    const GLenum st = glCheckNamedFramebufferStatus(f.id(), GL_DRAW_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE) throw RenderError("framebuffer incomplete (status " + std::to_string(st) + ")");
    return f;
}

gl::Texture makeLut1D(int n, bool repeat) {
    gl::Texture t = gl::createTexture(GL_TEXTURE_1D);
    glTextureStorage1D(t.id(), 1, GL_RGBA32F, n);
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_WRAP_S, repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    return t;
}

} // namespace

// Trilinear filtering, clamped at the faces: how volume textures are sampled.
void setLinearClamp3D(const gl::Texture& t) {
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum w : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTextureParameteri(t.id(), w, GL_CLAMP_TO_EDGE);
}

// Per-voxel central differences of the uploaded values, in normalised value per voxel step
// along each index axis: (f(i+1) - f(i-1)) / 2 with edge voxels repeated. Trilinear
// interpolation of these equals the central difference of trilinearly interpolated values one
// voxel apart (what the shader computes without this texture). The texture has one ghost voxel
// on every side so that this also holds within half a voxel of the faces, where the shader's
// difference falls linearly to 0 at the ghost: a ghost's component along the axis it lies
// outside is 0, the others repeat the nearest voxel's.
gl::Texture makeGradientTexture(const std::vector<std::uint16_t>& v, glm::ivec3 d) {
    const glm::ivec3 p = d + 2;  // padded
    const std::size_t n = std::size_t(p.x) * p.y * p.z;
    std::vector<std::uint16_t> half(n * 4, 0);
    auto idx = [&](int i, int j, int k) { return std::size_t(i) + std::size_t(d.x) * (std::size_t(j) + std::size_t(d.y) * k); };
    auto toHalf = [](float f) {
        // IEEE binary16 with round-to-nearest; gradients are small, no infinities arise.
        std::uint32_t x;
        std::memcpy(&x, &f, 4);
        const std::uint32_t sign = (x >> 16) & 0x8000u;
        int e = int((x >> 23) & 0xff) - 127 + 15;
        std::uint32_t m = x & 0x7fffffu;
        if (e <= 0) {
            if (e < -10) return std::uint16_t(sign);
            m |= 0x800000u;
            const int shift = 14 - e;
            std::uint32_t r = m >> shift;
            if ((m >> (shift - 1)) & 1u) ++r;
            return std::uint16_t(sign | r);
        }
        if (e >= 31) return std::uint16_t(sign | 0x7bffu);
        std::uint32_t r = (std::uint32_t(e) << 10) | (m >> 13);
        if (m & 0x1000u) ++r;
        return std::uint16_t(sign | r);
    };
    const float s = 1.0f / (2.0f * 65535.0f);
    for (int pk = 0; pk < p.z; ++pk)
        for (int pj = 0; pj < p.y; ++pj)
            for (int pi = 0; pi < p.x; ++pi) {
                const int i = std::clamp(pi - 1, 0, d.x - 1), j = std::clamp(pj - 1, 0, d.y - 1), k = std::clamp(pk - 1, 0, d.z - 1);
                const bool outX = pi == 0 || pi == p.x - 1, outY = pj == 0 || pj == p.y - 1, outZ = pk == 0 || pk == p.z - 1;
                const float gx = outX ? 0.0f : float(int(v[idx(std::min(i + 1, d.x - 1), j, k)]) - int(v[idx(std::max(i - 1, 0), j, k)])) * s;
                const float gy = outY ? 0.0f : float(int(v[idx(i, std::min(j + 1, d.y - 1), k)]) - int(v[idx(i, std::max(j - 1, 0), k)])) * s;
                const float gz = outZ ? 0.0f : float(int(v[idx(i, j, std::min(k + 1, d.z - 1))]) - int(v[idx(i, j, std::max(k - 1, 0))])) * s;
                std::uint16_t* o = &half[(std::size_t(pi) + std::size_t(p.x) * (std::size_t(pj) + std::size_t(p.y) * pk)) * 4];
                o[0] = toHalf(gx); o[1] = toHalf(gy); o[2] = toHalf(gz); o[3] = 0;
            }
    gl::Texture t = gl::createTexture(GL_TEXTURE_3D);
    glTextureStorage3D(t.id(), 1, GL_RGBA16F, p.x, p.y, p.z);
    if (glGetError() == GL_OUT_OF_MEMORY) throw RenderError("not enough GPU memory for the gradient texture");
    glTextureSubImage3D(t.id(), 0, 0, 0, 0, p.x, p.y, p.z, GL_RGBA, GL_HALF_FLOAT, half.data());
    setLinearClamp3D(t);
    gl::checkError("uploading the gradient texture");
    return t;
}

struct Renderer::Impl {
    ProcLoader loader;
    gl::ShaderLibrary shaders;
    gl::VertexArray vao;
    std::shared_ptr<const Volume> volume;
    gl::Texture volumeTex;
    gl::Texture gradientTex;   // per-voxel central differences (RGB16F), made on first use
    std::vector<std::uint16_t> texels;  // the uploaded values, kept to build the gradients
    // Min and max uploaded value of each 8^3 brick, over the brick and a one-voxel apron (what
    // trilinear samples inside the brick can read): empty-space skipping.
    static constexpr int kBrick = 8;
    glm::ivec3 bricks{0};
    std::vector<std::uint16_t> brickMin, brickMax;

    void buildBricks(glm::ivec3 dm) {
        bricks = (dm + kBrick - 1) / kBrick;
        const std::size_t nb = std::size_t(bricks.x) * bricks.y * bricks.z;
        brickMin.assign(nb, 65535);
        brickMax.assign(nb, 0);
        for (int k = 0; k < dm.z; ++k)
            for (int j = 0; j < dm.y; ++j)
                for (int i = 0; i < dm.x; ++i) {
                    const std::uint16_t v = texels[std::size_t(i) + std::size_t(dm.x) * (std::size_t(j) + std::size_t(dm.y) * k)];
                    // A voxel is read by samples in its own brick and, through the apron, by
                    // those of the neighbouring bricks it borders.
                    for (int bk = std::max(0, (k - 1) / kBrick); bk <= std::min(bricks.z - 1, (k + 1) / kBrick); ++bk)
                        for (int bj = std::max(0, (j - 1) / kBrick); bj <= std::min(bricks.y - 1, (j + 1) / kBrick); ++bj)
                            for (int bi = std::max(0, (i - 1) / kBrick); bi <= std::min(bricks.x - 1, (i + 1) / kBrick); ++bi) {
                                const std::size_t b = std::size_t(bi) + std::size_t(bricks.x) * (std::size_t(bj) + std::size_t(bricks.y) * bk);
                                brickMin[b] = std::min(brickMin[b], v);
                                brickMax[b] = std::max(brickMax[b], v);
                            }
                }
    }
    double autoGradScale = 1;
    gl::Texture tfLut, hvLut, hdLut, profileLut;

    // Frame targets.
    int w = 0, h = 0;
    HaloFieldLayout field;  // the halo field's resolution (HaloFieldLayout)
    int fw = 0, fh = 0;
    gl::Texture color[2], acc[2], seed, h0, spread[2], out;
    gl::Texture seedReduced;  // S at the field's resolution (the mask of a reduced field)
    gl::Framebuffer slabFbo[2], updateFbo[2][2], gradFbo, spreadFbo[2], outFbo, mergeFbo;
    gl::Texture seedChunk;             // the seeds of the current chunk alone
    std::vector<gl::Query> seedQueries;  // per chunk: did the merge grow S?
    int ci = 0, ai = 0;       // current colour / accumulation index
    GLuint lastField = 0;     // texture holding the last generated field
    gl::Texture sliceRange;   // RG32I: first/last plane per pixel
    std::vector<std::int32_t> rangeData;
    std::vector<double> rangeKey;  // the FrameSetup the ranges were computed for
    std::vector<gl::Texture> pending;  // fields waiting out the depth window (ring)
    int pendingW = 0, pendingH = 0;
    int passes = 0;

    void ensureTargets(int width, int height) {
        if (width == w && height == h) return;
        w = width;
        h = height;
        for (int k = 0; k < 2; ++k) {
            color[k] = makeTexture2D(w, h);
            acc[k] = makeTexture2D(w, h);
        }
        seed = makeTexture2D(w, h);
        seedChunk = makeTexture2D(w, h);
        mergeFbo = makeFbo({seed.id()});
        out = makeTexture2D(w, h);
        for (int k = 0; k < 2; ++k) {
            slabFbo[k] = makeFbo({color[k].id(), seedChunk.id()});
            for (int c = 0; c < 2; ++c) updateFbo[k][c] = makeFbo({acc[k].id(), color[c].id()});
        }
        sliceRange = makeTexture2D(w, h, GL_RG32I);
        rangeKey.clear();
        outFbo = makeFbo({out.id()});
        fw = fh = 0;
        gl::checkError("allocating frame targets");
    }

    // Halo field targets at 1/scale of the frame (bilinear when read at the frame's size).
    void ensureFieldTargets(const HaloFieldLayout& layout) {
        const bool same = layout.width == fw && layout.height == fh && layout.scaleQ64 == field.scaleQ64;
        field = layout;
        if (same) return;
        fw = layout.width;
        fh = layout.height;
        auto field = [&] {
            gl::Texture t = makeTexture2D(fw, fh);
            glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            return t;
        };
        h0 = field();
        for (int k = 0; k < 2; ++k) {
            spread[k] = field();
            spreadFbo[k] = makeFbo({spread[k].id()});
        }
        seedReduced = makeTexture2D(fw, fh);
        gradFbo = makeFbo({h0.id(), seedReduced.id()});
        pending.clear();
        pendingW = pendingH = 0;
        gl::checkError("allocating halo field targets");
    }

    void clear(const gl::Texture& t) { glClearTexImage(t.id(), 0, GL_RGBA, GL_FLOAT, nullptr); }

    void draw(GLuint prog) {
        glUseProgram(prog);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        ++passes;
    }

    // Gradient + N spreading passes from `seedTex`; returns the texture holding H.
    GLuint generate(GLuint seedTex, int n, glm::dvec4 d) {
        const GLuint gp = shaders.program("fullscreen.vert", "halo_gradient.frag");
        Uniforms{gp}.i("uScaleQ64", field.scaleQ64);
        Uniforms{gp}.i2("uFieldMax", {fw - 1, fh - 1});
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gradFbo.id());
        glBindTextureUnit(0, seedTex);
        draw(gp);
        GLuint prev = h0.id();
        const GLuint sp = shaders.program("fullscreen.vert", "halo_spread.frag");
        const Uniforms u{sp};
        u.v4("uSpread", d);
        glBindTextureUnit(1, h0.id());
        for (int i = 1; i <= n; ++i) {
            const int k = (i - 1) & 1;
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, spreadFbo[k].id());
            glBindTextureUnit(0, prev);
            u.i("uStepPx", 1 << (n - i));
            draw(sp);
            prev = spread[k].id();
        }
        return prev;
    }
};

Renderer::Renderer(const ProcLoader& loader) : d_(std::make_unique<Impl>()) {
    d_->loader = loader;
    auto trampoline = [](void* user, const char* name) -> GLADapiproc {
        return reinterpret_cast<GLADapiproc>((*static_cast<ProcLoader*>(user))(name));
    };
    const int version = gladLoadGLUserPtr(trampoline, &d_->loader);
    if (!version) throw ContextError("cannot load OpenGL entry points (no current context?)");
    const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major < 4 || (major == 4 && minor < 5))
        throw ContextError("OpenGL 4.5 is required; the context offers " + std::to_string(major) +
                           "." + std::to_string(minor) + " (" + glInfo() + ")");
    d_->vao = gl::createVertexArray();
    d_->tfLut = makeLut1D(kTfSize, false);
    d_->hvLut = makeLut1D(kHvSize, false);
    d_->hdLut = makeLut1D(kHdSize, true);
    d_->profileLut = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(d_->profileLut.id(), 1, GL_RGBA32F, kProfileSize, kMaxHalos);
    glTextureParameteri(d_->profileLut.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(d_->profileLut.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(d_->profileLut.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(d_->profileLut.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl::checkError("creating the renderer");
}

Renderer::~Renderer() = default;

std::string Renderer::glInfo() const {
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(r ? r : "?") + ", OpenGL " + (v ? v : "?");
}

int Renderer::max3DTextureSize() const {
    GLint n = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &n);
    return n;
}

const Volume* Renderer::volume() const { return d_->volume.get(); }

void Renderer::setVolume(std::shared_ptr<const Volume> vol) {
    if (!vol || vol->voxelCount() == 0) throw RenderError("no volume to upload");
    const glm::ivec3 dm = vol->dims();
    const int maxSize = max3DTextureSize();
    if (dm.x > maxSize || dm.y > maxSize || dm.z > maxSize)
        throw RenderError("volume " + std::to_string(dm.x) + "x" + std::to_string(dm.y) + "x" +
                          std::to_string(dm.z) + " exceeds this GPU's 3D texture limit of " +
                          std::to_string(maxSize) + " per axis; load it downsampled");
    // Normalised 16-bit values: enough precision for 12-bit CT and any 8/16-bit data, half the
    // memory of float. Non-finite floats map to 0 (the range minimum), as in Volume::normalized.
    const std::size_t n = vol->voxelCount();
    std::vector<std::uint16_t> texels(n);
    const double lo = vol->minValue(), hi = vol->maxValue();
    const double scale = hi > lo ? 65535.0 / (hi - lo) : 0.0;
    auto convert = [&](auto* p) {
        for (std::size_t i = 0; i < n; ++i) {
            const double v = double(p[i]);
            texels[i] = std::isfinite(v) ? std::uint16_t(std::clamp((v - lo) * scale + 0.5, 0.0, 65535.0)) : 0;
        }
    };
    switch (vol->type()) {
    case VoxelType::UInt8: convert(reinterpret_cast<const std::uint8_t*>(vol->data())); break;
    case VoxelType::UInt16: convert(reinterpret_cast<const std::uint16_t*>(vol->data())); break;
    case VoxelType::Int16: convert(reinterpret_cast<const std::int16_t*>(vol->data())); break;
    case VoxelType::Float32: convert(reinterpret_cast<const float*>(vol->data())); break;
    }
    while (glGetError() != GL_NO_ERROR) {}
    gl::Texture t = gl::createTexture(GL_TEXTURE_3D);
    glTextureStorage3D(t.id(), 1, GL_R16, dm.x, dm.y, dm.z);
    if (glGetError() == GL_OUT_OF_MEMORY)
        throw RenderError("not enough GPU memory for a " + std::to_string(n * 2 >> 20) +
                          " MiB volume texture; load it downsampled");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage3D(t.id(), 0, 0, 0, 0, dm.x, dm.y, dm.z, GL_RED, GL_UNSIGNED_SHORT, texels.data());
    setLinearClamp3D(t);
    gl::checkError("uploading the volume");
    d_->volumeTex = std::move(t);
    d_->gradientTex.reset();
    d_->texels = std::move(texels);
    d_->buildBricks(dm);
    d_->volume = std::move(vol);
    d_->autoGradScale = autoGradientScale(*d_->volume);
}

FrameStats Renderer::render(const Scene& scene, int width, int height, const RenderOptions& options) {
    Impl& d = *d_;
    if (!d.volume) throw RenderError("no volume loaded");
    const auto t0 = std::chrono::steady_clock::now();
    // Errors left by the caller's own GL work are not this frame's.
    while (glGetError() != GL_NO_ERROR) {}
    const Volume& vol = *d.volume;
    const FrameSetup fs = makeFrameSetup(scene, vol, width, height);
    GLint maxView[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxView);
    if (width > maxView[0] || height > maxView[1])
        throw RenderError("viewport " + std::to_string(width) + "x" + std::to_string(height) +
                          " exceeds the GL limit " + std::to_string(maxView[0]) + "x" + std::to_string(maxView[1]));
    gl::FramebufferGuard guard;
    d.ensureTargets(width, height);
    const HaloFieldLayout layout = haloFieldLayout(scene.haloSettings, width, height);
    const bool fieldScaled = layout.scaleQ64 != 64;
    d.ensureFieldTargets(layout);
    d.passes = 0;
    FrameStats stats;
    stats.slices = fs.sliceCount;

    // Halo channels: which are active, of which type, which influences need evaluating.
    glm::dvec4 active(0), linked(0), alpha(0), beta(0), gscale(1), hdMean(1), opScale(0),
        spreadD(0), focusT(0), focusOn(0);
    glm::vec4 focus[kMaxHalos] = {};
    int occMask = 0, emiMask = 0;
    bool hvTexture = false, hdTexture = false, anyFocus = false;
    std::vector<float> hv(kHvSize * 4, 1.0f), hd(kHdSize * 4, 1.0f), prof(kProfileSize * kMaxHalos * 4, 0.0f);
    for (int j = 0; j < kMaxHalos && j < int(scene.halos.size()); ++j) {
        const HaloParams& p = scene.halos[j];
        if (!p.enabled || !(p.opacityScale > 0)) continue;
        active[j] = 1;
        (p.type == HaloType::Occlusive ? occMask : emiMask) |= 1 << j;
        linked[j] = p.linkToTransferFunction ? 1 : 0;
        alpha[j] = p.alpha;
        beta[j] = p.beta;
        gscale[j] = p.gradientScale > 0 ? p.gradientScale : d.autoGradScale;
        hdMean[j] = p.directionalInfluence.mean();
        opScale[j] = p.opacityScale;
        spreadD[j] = std::clamp(p.spread, 0.0, 1.0);
        // h_v needs the texture unless it is linked or the constant 1.
        if (!p.linkToTransferFunction && !(p.valueInfluence.isConstant() && p.valueInfluence.evaluate(0.0) == 1.0))
            hvTexture = true;
        if (!p.directionalInfluence.isConstant()) hdTexture = true;
        if (p.focus.enabled) {
            anyFocus = true;
            focusOn[j] = 1;
            focus[j] = glm::vec4(glm::vec3(p.focus.point), float(p.focus.radius));
            focusT[j] = p.focus.transition;
        }
        for (int i = 0; i < kHvSize; ++i) hv[i * 4 + j] = float(p.valueInfluence.evaluate(double(i) / (kHvSize - 1)));
        for (int i = 0; i < kHdSize; ++i)
            hd[i * 4 + j] = float(p.directionalInfluence.evaluate((i + 0.5) / kHdSize * 2.0 * std::numbers::pi));
        for (int i = 0; i < kProfileSize; ++i) {
            const glm::dvec4 c = p.profile.evaluate(double(i) / (kProfileSize - 1));
            for (int k = 0; k < 4; ++k) prof[(std::size_t(j) * kProfileSize + i) * 4 + k] = float(c[k]);
        }
    }
    const bool anyHalo = (occMask | emiMask) != 0;

    const auto tf = scene.transferFunction.bake(kTfSize);
    glTextureSubImage1D(d.tfLut.id(), 0, 0, kTfSize, GL_RGBA, GL_FLOAT, tf.data());
    if (anyHalo) {
        glTextureSubImage1D(d.hvLut.id(), 0, 0, kHvSize, GL_RGBA, GL_FLOAT, hv.data());
        glTextureSubImage1D(d.hdLut.id(), 0, 0, kHdSize, GL_RGBA, GL_FLOAT, hd.data());
        glTextureSubImage2D(d.profileLut.id(), 0, 0, 0, kProfileSize, kMaxHalos, GL_RGBA, GL_FLOAT, prof.data());
    }

    // At half resolution one pass fewer reaches (about) as far in frame pixels.
    // Empty-space skipping: the bounding box of the bricks whose values can be visible (the
    // transfer function's opacity) or seed an active halo; rays are clipped to it. Exact: the
    // samples left out would add neither colour nor seeds. Lookup tables are checked one entry
    // beyond each range, as GL_LINEAR reads the neighbouring entry.
    FrameSetup fsClip = fs;
    {
        // Prefix counts of the non-zero entries of each table: a brick's test is O(1).
        auto prefix = [](int lutSize, const std::vector<float>& lut, int channel) {
            std::vector<int> c(std::size_t(lutSize) + 1, 0);
            for (int i = 0; i < lutSize; ++i) c[i + 1] = c[i] + (lut[std::size_t(i) * 4 + channel] > 0.0f ? 1 : 0);
            return c;
        };
        const std::vector<int> tfCount = prefix(kTfSize, tf, 3);
        std::vector<int> hvCount[kMaxHalos];
        for (int j = 0; j < kMaxHalos; ++j)
            if (active[j] > 0 && !linked[j]) hvCount[j] = prefix(kHvSize, hv, j);
        auto occupied = [](int lutSize, const std::vector<int>& count, std::uint16_t lo, std::uint16_t hi) {
            const int a = std::max(0, int(std::floor(lo / 65535.0 * (lutSize - 1))) - 1);
            const int b = std::min(lutSize - 1, int(std::ceil(hi / 65535.0 * (lutSize - 1))) + 1);
            return count[b + 1] - count[a] > 0;
        };
        glm::ivec3 bLo(INT32_MAX), bHi(-1);
        for (int bk = 0; bk < d.bricks.z; ++bk)
            for (int bj = 0; bj < d.bricks.y; ++bj)
                for (int bi = 0; bi < d.bricks.x; ++bi) {
                    const std::size_t b = std::size_t(bi) + std::size_t(d.bricks.x) * (std::size_t(bj) + std::size_t(d.bricks.y) * bk);
                    const std::uint16_t lo = d.brickMin[b], hi = d.brickMax[b];
                    bool used = occupied(kTfSize, tfCount, lo, hi);
                    for (int j = 0; j < kMaxHalos && !used; ++j)
                        if (!hvCount[j].empty()) used = occupied(kHvSize, hvCount[j], lo, hi);
                    if (!used) continue;
                    bLo = glm::min(bLo, glm::ivec3(bi, bj, bk));
                    bHi = glm::max(bHi, glm::ivec3(bi, bj, bk));
                }
        const glm::dvec3 dm(fs.dims);
        if (bHi.x < 0) {
            fsClip.clipLo = fsClip.clipHi = glm::dvec3(0.5);  // nothing to see: an empty range
            fsClip.clipHi -= 1.0;
        } else {
            // Voxels bLo*8 .. bHi*8+7 (the apron is inside the brick ranges): samples beyond half
            // a voxel outside them read nothing else.
            // Intersected with the scene's crop box (already in fs).
            fsClip.clipLo = glm::max(fs.clipLo, glm::clamp((glm::dvec3(bLo * Impl::kBrick) - 0.5) / dm, 0.0, 1.0));
            fsClip.clipHi = glm::min(fs.clipHi, glm::clamp((glm::dvec3(bHi * Impl::kBrick + Impl::kBrick) + 0.5) / dm, 0.0, 1.0));
        }
    }

    const int N = layout.passes;
    const int M = anyHalo ? std::max(1, scene.haloSettings.slicesPerGeneration) : fs.sliceCount;

    // The pixel rectangle the volume covers, grown by the halo reach (sum of spreading steps,
    // plus the gradient's pixel). Everything outside it stays transparent.
    int rx0 = 0, ry0 = 0, rx1 = width, ry1 = height;
    {
        const glm::dmat4 proj = scene.camera.projection == Projection::Perspective
                                    ? glm::dmat4(glm::perspective(2.0 * std::atan(fs.tanHalfFovY), fs.aspect, 1e-3, 1e9))
                                    : glm::dmat4(glm::ortho(-fs.orthoHalfHeight * fs.aspect, fs.orthoHalfHeight * fs.aspect,
                                                            -fs.orthoHalfHeight, fs.orthoHalfHeight, -1e9, 1e9));
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
        bool behind = false;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 t((c & 1 ? fsClip.clipHi.x : fsClip.clipLo.x), (c & 2 ? fsClip.clipHi.y : fsClip.clipLo.y),
                               (c & 4 ? fsClip.clipHi.z : fsClip.clipLo.z));
            const glm::dvec3 p = (t - 0.5) * fs.extent;
            const glm::dvec4 e = fs.view * glm::dvec4(fs.axes * p, 1.0);
            if (fs.perspective && -e.z < 1e-3) { behind = true; break; }
            const glm::dvec4 q = proj * e;
            const double sx = (q.x / q.w * 0.5 + 0.5) * width, sy = (q.y / q.w * 0.5 + 0.5) * height;
            x0 = std::min(x0, sx); x1 = std::max(x1, sx); y0 = std::min(y0, sy); y1 = std::max(y1, sy);
        }
        if (!behind) {
            const double grow = 2.0 + (anyHalo ? double(1 << N) * layout.scale() + layout.scale() : 0.0);
            rx0 = std::clamp(int(std::floor(x0 - grow)), 0, width);
            ry0 = std::clamp(int(std::floor(y0 - grow)), 0, height);
            rx1 = std::clamp(int(std::ceil(x1 + grow)), 0, width);
            ry1 = std::clamp(int(std::ceil(y1 + grow)), 0, height);
        }
    }

    // The fixed-function state of every pass over the frame: the frame's viewport, scissored to
    // the rectangle the volume and its halos cover.
    auto passState = [&] {
        glBindVertexArray(d.vao.id());
        glViewport(0, 0, width, height);
        glDisable(GL_BLEND);
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_SCISSOR_TEST);
        glScissor(rx0, ry0, std::max(0, rx1 - rx0), std::max(0, ry1 - ry0));
    };
    passState();
    d.ci = 0;
    d.ai = 0;
    d.clear(d.color[0]);
    d.clear(d.color[1]);
    d.clear(d.seed);
    d.clear(d.seedChunk);
    if (anyHalo) {
        d.clear(d.acc[0]);
        d.clear(d.acc[1]);
        d.clear(d.h0);
        d.clear(d.spread[0]);
        d.clear(d.spread[1]);
    }
    d.lastField = d.h0.id();

    std::vector<std::string> defs;
    if (fs.perspective) defs.push_back("PERSPECTIVE");
    if (scene.render.precomputedGradients) {
        defs.push_back("GRADIENT_TEXTURE");
        if (!d.gradientTex) d.gradientTex = makeGradientTexture(d.texels, vol.dims());
    }
    if (scene.render.shading) defs.push_back("SHADING");
    if (anyHalo) defs.push_back("HALOS");
    if (hvTexture) defs.push_back("HV_TEXTURE");
    if (hdTexture) defs.push_back("HD_TEXTURE");
    if (anyFocus) defs.push_back("FOCUS");
    defs.push_back("SEED_SUBSTEPS " + std::to_string(anyHalo ? std::clamp(scene.render.seedSubsteps, 1, kMaxSeedSubsteps) : 1));
    defs.push_back("OCC_MASK " + std::to_string(occMask));
    defs.push_back("EMI_MASK " + std::to_string(emiMask));
    const GLuint slab = d.shaders.program("fullscreen.vert", "slab.frag", defs);
    stats.features = defs;
    const Uniforms u{slab};
    const glm::dmat4 eyeToWorld = glm::inverse(fs.view);
    const glm::dvec3 sp = vol.spacing();
    u.m4("uEyeToTex", fs.eyeToTex);
    u.m4("uEyeToWorld", eyeToWorld);
    u.m3("uWorldToEye", glm::dmat3(fs.view));
    u.m3("uAxes", fs.axes);
    u.v2("uViewport", {width, height});
    u.f("uTanHalfFov", fs.tanHalfFovY);
    u.f("uAspect", fs.aspect);
    u.f("uOrthoHalfHeight", fs.orthoHalfHeight);
    u.f("uDmin", fs.dmin);
    u.f("uStep", fs.step);
    u.f("uUnit", fs.unitLength);
    u.i("uSliceCount", fs.sliceCount);
    u.v3("uTexStep", 1.0 / glm::dvec3(fs.dims));
    u.v3("uVolumeDims", glm::dvec3(fs.dims));
    u.v3("uGradAxis", fs.unitLength / (2.0 * sp));
    const Lighting& L = scene.render.lighting;
    u.v4("uLight", {L.ambient, L.diffuse, L.specular, L.shininess});
    u.f("uTermination", anyHalo ? 2.0 : scene.render.earlyTermination);
    const double tfMax = scene.transferFunction.maxAlpha();
    u.f("uTfMaxAlphaInv", tfMax > 0 ? 1.0 / tfMax : 0.0);
    u.v4("uActive", active);
    u.v4("uLinked", linked);
    u.v4("uHaloAlpha", alpha);
    u.v4("uHaloBeta", beta);
    u.v4("uGradScale", gscale);
    u.v4("uHdMean", hdMean);
    u.v4("uOpacityScale", opScale);
    glProgramUniform4fv(slab, u.loc("uFocus"), kMaxHalos, &focus[0][0]);
    u.v4("uFocusTransition", focusT);
    u.v4("uFocusEnabled", focusOn);

    GLuint update = 0;
    if (anyHalo) {
        std::vector<std::string> ud = {"EMI_MASK " + std::to_string(emiMask)};
        if (fieldScaled) ud.push_back("FIELD_SCALED");
        update = d.shaders.program("fullscreen.vert", "halo_update.frag", ud);
        const Uniforms uu{update};
        uu.v4("uActive", active);
        uu.v4("uOpacityScale", opScale);
        uu.f("uFieldScale", layout.scale());
        uu.i("uScaleQ64", layout.scaleQ64);
    }
    // Per-pixel slice ranges (recomputed only when the view changes).
    {
        std::vector<double> key = {double(width), double(height), fs.dmin, fs.step, double(fs.sliceCount),
                                   fs.tanHalfFovY, fs.orthoHalfHeight, fs.perspective ? 1.0 : 0.0,
                                   fsClip.clipLo.x, fsClip.clipLo.y, fsClip.clipLo.z,
                                   fsClip.clipHi.x, fsClip.clipHi.y, fsClip.clipHi.z};
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) key.push_back(fs.eyeToTex[c][r]);
        for (const glm::dvec4& pl : fs.planesEye)
            for (int c = 0; c < 4; ++c) key.push_back(pl[c]);
        if (key != d.rangeKey) {
            d.rangeData.assign(std::size_t(width) * height * 2, 0);
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    glm::dvec3 o, dir;
                    fs.ray(x, y, o, dir);
                    int k0 = 1, k1 = 0;
                    if (!fsClip.sliceRange(o, dir, k0, k1)) { k0 = 1; k1 = 0; }
                    d.rangeData[(std::size_t(y) * width + x) * 2] = k0;
                    d.rangeData[(std::size_t(y) * width + x) * 2 + 1] = k1;
                }
            glTextureSubImage2D(d.sliceRange.id(), 0, 0, 0, width, height, GL_RG_INTEGER, GL_INT, d.rangeData.data());
            d.rangeKey = std::move(key);
        }
    }
    // The state every slab pass relies on. Set again after each progress callback: a caller
    // that processes events there (or shares the context) may have changed the viewport, the
    // scissor or the bindings.
    auto frameState = [&] {
        passState();
        glBindTextureUnit(7, d.sliceRange.id());
        if (d.gradientTex) glBindTextureUnit(8, d.gradientTex.id());
        glBindTextureUnit(0, d.volumeTex.id());
        glBindTextureUnit(1, d.tfLut.id());
        glBindTextureUnit(4, d.profileLut.id());
        glBindTextureUnit(5, d.hvLut.id());
        glBindTextureUnit(6, d.hdLut.id());
    };
    frameState();

    // Fields wait `lag` generations in a ring of textures before they are applied (depth
    // window, see CpuReference.cpp).
    const int lag = anyHalo ? haloLagGenerations(scene.haloSettings, scene.render.sampleDistance, M) : 0;
    if (int(d.pending.size()) < lag || d.pendingW != width || d.pendingH != height) {
        if (d.pendingW != width || d.pendingH != height) d.pending.clear();
        while (int(d.pending.size()) < lag) d.pending.push_back(makeTexture2D(d.fw, d.fh));
        for (auto& t : d.pending) {
            glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        }
        d.pendingW = width;
        d.pendingH = height;
    }
    int generated = 0;
    auto applyField = [&](GLuint field) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.updateFbo[1 - d.ai][1 - d.ci].id());
        glBindTextureUnit(0, field);
        glBindTextureUnit(1, d.acc[d.ai].id());
        glBindTextureUnit(2, d.color[d.ci].id());
        glBindTextureUnit(3, d.seed.id());
        glBindTextureUnit(4, d.profileLut.id());
        glBindTextureUnit(9, d.seedReduced.id());
        d.draw(update);
        d.ai = 1 - d.ai;
        d.ci = 1 - d.ci;
    };
    // The halo field depends on S alone: generation runs only when the last merge grew S
    // (conditional rendering on that merge's occlusion query; no wait on the CPU).
    GLuint lastQuery = 0;
    auto generation = [&] {
        if (lastQuery) glBeginConditionalRender(lastQuery, GL_QUERY_WAIT);
        if (fieldScaled) {
            glViewport(0, 0, d.fw, d.fh);
            const int fx0 = fieldPixelOf(rx0, layout.scaleQ64), fy0 = fieldPixelOf(ry0, layout.scaleQ64);
            glScissor(fx0, fy0, fieldPixelOf(std::max(rx0, rx1 - 1), layout.scaleQ64) - fx0 + 2,
                      fieldPixelOf(std::max(ry0, ry1 - 1), layout.scaleQ64) - fy0 + 2);
        }
        const GLuint field = d.generate(d.seed.id(), N, spreadD);
        if (lastQuery) glEndConditionalRender();
        if (fieldScaled) {
            passState();
        }
        d.lastField = field;
        ++stats.generations;
        if (lag == 0) {
            applyField(field);
        } else {
            const int slot = generated % lag;
            if (generated >= lag) applyField(d.pending[slot].id());  // the field from `lag` ago
            glCopyImageSubData(field, GL_TEXTURE_2D, 0, 0, 0, 0, d.pending[slot].id(), GL_TEXTURE_2D, 0, 0, 0, 0,
                               d.fw, d.fh, 1);
        }
        ++generated;
        // Restore the slab pass's bindings.
        glBindTextureUnit(0, d.volumeTex.id());
        glBindTextureUnit(1, d.tfLut.id());
    };

    const int chunks = (fs.sliceCount + M - 1) / M;
    stats.chunks = chunks;
    GLuint merge = 0;
    if (anyHalo) {
        merge = d.shaders.program("fullscreen.vert", "halo_merge.frag");
        while (int(d.seedQueries.size()) < chunks) {
            GLuint q = 0;
            glCreateQueries(GL_SAMPLES_PASSED, 1, &q);
            d.seedQueries.emplace_back(q);
        }
    }
    for (int g = 0; g < chunks; ++g) {
        if (options.progress && !options.progress(double(g) / chunks)) {
            glDisable(GL_SCISSOR_TEST);
            throw Cancelled();
        }
        if (options.progress) frameState();
        if (g > 0 && anyHalo) generation();
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.slabFbo[1 - d.ci].id());
        glBindTextureUnit(2, d.color[d.ci].id());
        glBindTextureUnit(3, d.acc[d.ai].id());
        u.i("uKBegin", g * M);
        u.i("uKEnd", std::min(fs.sliceCount, (g + 1) * M) - 1);
        d.draw(slab);
        d.ci = 1 - d.ci;
        if (anyHalo) {  // fold the chunk's seeds into S, noting whether S grew
            glTextureBarrier();
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.mergeFbo.id());
            glBindTextureUnit(0, d.seedChunk.id());
            glBindTextureUnit(1, d.seed.id());
            lastQuery = d.seedQueries[g].id();
            glBeginQuery(GL_SAMPLES_PASSED, lastQuery);
            d.draw(merge);
            glEndQuery(GL_SAMPLES_PASSED);
            glTextureBarrier();
            glBindTextureUnit(0, d.volumeTex.id());
            glBindTextureUnit(1, d.tfLut.id());
        }
    }
    if (emiMask) {
        generation();
        // Flush the fields still waiting, oldest first.
        for (int g = std::max(0, generated - lag); lag > 0 && g < generated; ++g) applyField(d.pending[g % lag].id());
    }

    // Final: over the background, whole viewport.
    glDisable(GL_SCISSOR_TEST);
    const GLuint fin = d.shaders.program("fullscreen.vert", "final.frag");
    const Uniforms uf{fin};
    const glm::dvec4 bg = scene.render.background;
    uf.v4("uBackground", scene.render.transparentBackground ? glm::dvec4(0) : glm::dvec4(glm::dvec3(bg) * bg.a, bg.a));
    uf.i2("uOffset", {0, 0});
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.outFbo.id());
    glBindTextureUnit(0, d.color[d.ci].id());
    d.draw(fin);
    glFinish();
    gl::checkError("rendering a frame");
    if (anyHalo) {  // how many generations the queries let through (for the statistics)
        for (int g = 0; g < chunks; ++g) {
            if (g == chunks - 1 && !emiMask) break;
            GLuint any = 1;
            glGetQueryObjectuiv(d.seedQueries[g].id(), GL_QUERY_RESULT, &any);
            if (!any) ++stats.skippedGenerations;
        }
    }
    stats.passes = d.passes;
    stats.programs = int(d.shaders.cachedPrograms());
    stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return stats;
}

Image Renderer::readImage() const {
    Image img(d_->w, d_->h);
    if (d_->w > 0)
        glGetTextureImage(d_->out.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(img.pixels.size() * sizeof(float)), img.pixels.data());
    return img;
}

HaloBuffers Renderer::readHaloBuffers() const {
    HaloBuffers b;
    const std::size_t n = std::size_t(d_->w) * d_->h * 4;
    auto read = [&](GLuint t, std::vector<float>& v) {
        v.resize(n);
        if (n) glGetTextureImage(t, 0, GL_RGBA, GL_FLOAT, GLsizei(n * sizeof(float)), v.data());
    };
    read(d_->seed.id(), b.seed);
    b.fieldWidth = d_->fw;
    b.fieldHeight = d_->fh;
    b.field.resize(std::size_t(d_->fw) * d_->fh * 4);
    if (!b.field.empty())
        glGetTextureImage(d_->lastField, 0, GL_RGBA, GL_FLOAT, GLsizei(b.field.size() * sizeof(float)), b.field.data());
    read(d_->acc[d_->ai].id(), b.accumulated);
    return b;
}

void Renderer::drawTo(unsigned fbo, int x, int y, int width, int height) const {
    Impl& d = *d_;
    if (d.w == 0) return;
    gl::FramebufferGuard guard;
    const GLuint fin = d.shaders.program("fullscreen.vert", "final.frag");
    const Uniforms uf{fin};
    uf.v4("uBackground", glm::dvec4(0));
    uf.i2("uOffset", {x, y});
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    glViewport(x, y, width, height);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glBindVertexArray(d.vao.id());
    glBindTextureUnit(0, d.out.id());
    d.draw(fin);
}

std::vector<float> Renderer::generateHaloField(const std::vector<float>& seedRGBA, int w, int h,
                                               int passes, glm::vec4 spread) {
    Impl& d = *d_;
    if (seedRGBA.size() != std::size_t(w) * h * 4) throw RenderError("seed image size mismatch");
    gl::FramebufferGuard guard;
    d.ensureTargets(w, h);
    d.ensureFieldTargets(haloFieldLayout(HaloSharedSettings{}, w, h));
    glTextureSubImage2D(d.seed.id(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, seedRGBA.data());
    glBindVertexArray(d.vao.id());
    glViewport(0, 0, w, h);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    const GLuint field = d.generate(d.seed.id(), std::clamp(passes, 0, 16), glm::dvec4(spread));
    std::vector<float> out(seedRGBA.size());
    glGetTextureImage(field, 0, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(float)), out.data());
    gl::checkError("generating a halo field");
    return out;
}

} // namespace halo
