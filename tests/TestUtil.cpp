#include "TestUtil.h"
#include "halo/SceneIO.h"
#include "halo/VolumeIO.h"

#include "halo/FrameSetup.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace halo::test {

Renderer& renderer() {
    static std::unique_ptr<GLContext> ctx = createHeadlessContext(ContextKind::OSMesa);
    static Renderer r(ctx->loader());
    return r;
}

Frame renderFrame(const std::shared_ptr<Volume>& v, const Scene& s, const RenderOptions& o) {
    Renderer& r = renderer();
    r.setVolume(v);
    Frame f;
    f.stats = r.render(s, s.width, s.height, o);
    f.image = r.readImage();
    f.buffers = r.readHaloBuffers();
    return f;
}

double largestDifference(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return 1e30;
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(double(a[i]) - double(b[i])));
    return m;
}

Volume makeSpheres(glm::ivec3 d, glm::dvec3 spacing) {
    Volume v(d, VoxelType::UInt8, spacing);
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 3.0);
    const glm::dvec3 ext = v.extent();
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) * spacing - ext * 0.5;
                const double r1 = glm::length(p - glm::dvec3(-0.12, 0, 0) * ext) / (0.3 * glm::length(ext) / std::sqrt(3.0));
                const double r2 = glm::length(p - glm::dvec3(0.18, 0.1, 0.05) * ext) / (0.18 * glm::length(ext) / std::sqrt(3.0));
                double val = 10;
                val += 110 * std::clamp((1.0 - r1) * 6.0, 0.0, 1.0);
                val += 120 * std::clamp((1.0 - r2) * 6.0, 0.0, 1.0);
                v.setValue(i, j, k, std::clamp(val + noise(rng), 0.0, 255.0));
            }
    v.setValue(0, 0, 0, 255);
    v.setValue(1, 0, 0, 0);
    v.updateStatistics();
    return v;
}

Volume makeBlobFloat(glm::ivec3 d, glm::dvec3 spacing, bool nonFinite) {
    Volume v(d, VoxelType::Float32, spacing);
    const glm::dvec3 ext = v.extent();
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) {
                const glm::dvec3 q = ((glm::dvec3(i, j, k) + 0.5) * spacing - ext * 0.5) / (ext * 0.5);
                const double ring = glm::length(glm::dvec2(glm::length(glm::dvec2(q.x, q.y)) - 0.5, q.z)) - 0.22;
                const double plane = std::fabs(q.y + 0.55) - 0.06;
                double val = -50.0 + 1000.0 / (1.0 + std::exp(ring * 30.0)) + 600.0 / (1.0 + std::exp(plane * 40.0));
                v.setValue(i, j, k, val);
            }
    if (nonFinite) {
        v.setValue(d.x / 2, d.y / 2, d.z / 2, std::numeric_limits<double>::quiet_NaN());
        v.setValue(1, 1, 1, std::numeric_limits<double>::infinity());
        v.setValue(2, 1, 1, -std::numeric_limits<double>::infinity());
    }
    v.updateStatistics();
    return v;
}

Scene sceneFor(const Volume& v, int w, int h) {
    Scene s = defaultScene(v);
    s.width = w;
    s.height = h;
    s.haloSettings.referenceSize = std::min(w, h);  // halo widths as designed at this size
    s.camera.fitTight(v.extent(), double(w) / h, v.displayAxes());
    return s;
}

void applyTemplate(Scene& s, const std::string& name) {
    applyPreset(s, builtinPreset(name));
    s.haloSettings.referenceSize = std::min(s.width, s.height);
}

std::string outputDir(const std::string& name) {
    const std::filesystem::path p = std::filesystem::path(HALO_TEST_OUTPUT) / name;
    std::filesystem::create_directories(p);
    return p.string();
}

Comparison compareGlCpu(const std::shared_ptr<Volume>& v, const Scene& s, const std::string& name,
                        double maxRmse, double maxAbs, int supersample) {
    Renderer& r = renderer();
    if (r.volume() != v.get()) r.setVolume(v);
    RenderOptions ro;
    ro.supersample = supersample;
    r.render(s, s.width, s.height, ro);
    const Image gl = r.readImage();
    CpuRenderOptions co;
    co.supersample = supersample;
    const Image cpu = renderCpuReference(*v, s, s.width, s.height, co);
    Comparison c;
    c.diff = compareImages(gl, cpu);
    if (c.diff.rmse > maxRmse || c.diff.maxAbs > maxAbs) {
        c.where = outputDir(name);
        ImageWriteOptions o;
        o.alpha = true;
        writeImage(c.where + "/gl.png", gl, o);
        writeImage(c.where + "/cpu.png", cpu, o);
        writeImage(c.where + "/diff.png", differenceImage(gl, cpu), {});
    }
    return c;
}

bool sharedDataAvailable() { return std::filesystem::exists(HALO_SHARED_DATA); }
std::string sharedData(const std::string& rel) { return std::string(HALO_SHARED_DATA) + "/" + rel; }

std::shared_ptr<Volume> sharedScan(const std::string& rel, int downsample) {
    const std::string path = sharedData(rel);
    if (!std::filesystem::exists(path)) return nullptr;
    LoadOptions o;
    o.downsample = downsample;
    return std::make_shared<Volume>(loadVolume(path, o));
}

std::shared_ptr<LabelMap> ballAndTopLabels(const Volume& v) {
    auto m = std::make_shared<LabelMap>();
    m->dims = v.dims();
    m->path = "synthetic";
    m->entries = {{0, "(none)", {0, 0, 0}}, {3, "Ball", {1, 0.8, 0}}, {9, "Top", {0.2, 0.4, 1}}};
    m->voxelCounts = {0, 0, 0};
    m->voxels.resize(std::size_t(m->dims.x) * m->dims.y * m->dims.z);
    const glm::dvec3 d(m->dims);
    for (int k = 0; k < m->dims.z; ++k)
        for (int j = 0; j < m->dims.y; ++j)
            for (int i = 0; i < m->dims.x; ++i) {
                const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) / d;
                int l = 0;
                if (glm::length(p - glm::dvec3(0.36, 0.5, 0.5)) < 0.22) l = 1;
                else if (p.z > 0.66) l = 2;
                m->voxels[m->index(i, j, k)] = std::uint16_t(l);
                ++m->voxelCounts[std::size_t(l)];
            }
    return m;
}

} // namespace halo::test
