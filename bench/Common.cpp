#include "Bench.h"

namespace halo::bench {

std::string today() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", std::localtime(&t));
    return buf;
}

Dataset loadDataset(const std::string& name, const Options& o) {
    Dataset d;
    d.name = name;
    if (name == "demo") {
        d.volume = std::make_shared<Volume>(makeDemoVolume(o.demoSize));
        if (o.demoSize != 192) d.name = "demo" + std::to_string(o.demoSize);
    } else {
        const std::string path = name == "cthead" ? o.cthead : name;
        d.volume = std::make_shared<Volume>(loadVolume(path));
        if (name != "cthead") d.name = fs::path(name).stem().string();
        else d.orientation = "LPI";  // as tests and docs show it (halo-render --orient LPI)
    }
    return d;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// The bench's base view: anterior, orthographic, framed by the bounding sphere so every pose
/// of a rotation shows the whole volume at the same scale. One sample a slice, no surface
/// sub-samples (the paper's renderer and VTK's; `--surface-subsamples` sets them), so that the
/// tables compare with the paper's and with those of earlier sessions.
Scene baseScene(const Volume& v, int size, double sampleDistance, const std::string& orientation) {
    Scene s = defaultScene(v);
    s.width = s.height = size;
    s.render.sampleDistance = sampleDistance;
    s.render.surfaceSubsamples = 1;
    s.halos.clear();
    s.camera.projection = Projection::Orthographic;
    s.volume.orientation = orientation;
    // Without an orientation the view keeps the index axes, as the tables were measured.
    s.camera.setStandardView(StandardView::Anterior, v.extent(),
                             orientation.empty() ? glm::dmat3(1.0) : sceneAxes(s, v));
    const double diameter = glm::length(v.extent());
    s.camera.target = glm::dvec3(0);
    s.camera.orthoHeight = diameter * 1.02;
    s.camera.distance = diameter;
    return s;
}

/// `steps` poses about each world axis (x, y, z) through the target, at 360 k / (steps + 1)
/// degrees, k = 1..steps: a full turn sampled evenly, leaving out the base view that all three
/// rotations share (steps = 2: 120 and 240 degrees, oblique views; steps = 1: 180 degrees).
std::vector<Camera> rotationPoses(const Camera& base, int steps) {
    std::vector<Camera> poses;
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const auto& axis : axes)
        for (int i = 0; i < steps; ++i) {
            Camera c = base;
            const double a = glm::radians(360.0 * (i + 1) / (steps + 1));
            c.rotation = glm::normalize(glm::angleAxis(a, axis) * base.rotation);
            poses.push_back(c);
        }
    return poses;
}

/// One halo: the paper's dark smooth halo (emissive). Four halos: that one, an occlusive depth
/// halo, a cyan glow (emissive) and a directional occlusive shadow, all on their own channels,
/// so "four" exercises both types and the directional influence. More: those four again in each
/// further group of four channels with their colours turned (the same seeding work a halo, so a
/// row shows what each further halo costs, not what its structures do).
std::vector<HaloParams> haloSet(int count) {
    const std::vector<HaloParams> four{builtinPreset("dark-depth-halo").halos.at(0),
                                       builtinPreset("depth-and-contour").halos.at(0),
                                       builtinPreset("cyan-glow").halos.at(0),
                                       builtinPreset("directional-shadow").halos.at(0)};
    std::vector<HaloParams> h;
    for (int j = 0; j < std::clamp(count, 0, kMaxHalos); ++j) {
        HaloParams p = four[std::size_t(j % 4)];
        if (j >= 4) {
            std::vector<ColorPoint> pts = p.profile.points();
            for (ColorPoint& c : pts) c.rgba = glm::dvec4(c.rgba.g, c.rgba.b, c.rgba.r, c.rgba.a);
            p.profile = ColorRamp(pts);
            p.name += " " + std::to_string(j / 4 + 1);
        }
        h.push_back(p);
    }
    return h;
}

/// An untimed frame of the scene at 8x the sample distance and M >= 8: it compiles the same
/// specialised programs (their defines do not depend on M or the sample distance) and allocates
/// the same targets, at a fraction of a frame's cost.
void warmUp(Renderer& r, Scene s, const Camera& pose, const RenderOptions& options) {
    s.camera = pose;
    s.render.sampleDistance *= 8;
    s.haloSettings.slicesPerGeneration = std::max(8, s.haloSettings.slicesPerGeneration);
    s.haloSettings.generations = 0;
    r.render(s, s.width, s.height, options);
}

/// Times one frame of the scene at `pose` into t; keeps its image if t has none yet and asked.
double timeOne(Renderer& r, Scene s, const Camera& pose, Timing& t, bool keepImage, const RenderOptions& options) {
    s.camera = pose;
    timespec c0{}, c1{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    const FrameStats st = r.render(s, s.width, s.height, options);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    t.cpuMs.push_back(1e3 * double(c1.tv_sec - c0.tv_sec) + 1e-6 * double(c1.tv_nsec - c0.tv_nsec));
    if (keepImage && t.first.width == 0) t.first = r.readImage();
    t.ms.push_back(st.milliseconds);
    t.slices += st.slices;
    t.chunks += st.chunks;
    t.generations += st.generations;
    t.passes += st.passes;
    t.generatedFraction += st.generatedFraction;
    t.slabFraction += st.slabFraction;
    t.terminatedFraction += st.terminatedFraction;
    t.raySamples += st.raySamples;
    return st.milliseconds;
}

void setCadence(Scene& s, int m) {
    s.haloSettings.slicesPerGeneration = m > 0 ? m : int(param::kSlicesPerGeneration.def);
    s.haloSettings.generations = m > 0 ? 0 : int(param::kGenerations.def);
}

/// Turns the sums of timeOne into means and the median.
void finish(Timing& t) {
    const double n = double(std::max<std::size_t>(1, t.ms.size()));
    t.slices /= n;
    t.chunks /= n;
    t.generations /= n;
    t.passes /= n;
    t.generatedFraction /= n;
    t.slabFraction /= n;
    t.terminatedFraction /= n;
    t.raySamples /= n;
    t.medianMs = median(t.ms);
    t.medianCpuMs = median(t.cpuMs);
    if (!t.ms.empty()) {
        t.minMs = *std::min_element(t.ms.begin(), t.ms.end());
        t.maxMs = *std::max_element(t.ms.begin(), t.ms.end());
    }
}

/// Every pose once in a row, after a warm-up when asked; keeps the first pose's image when asked.
Timing timeFrames(Renderer& r, const Scene& s, const std::vector<Camera>& poses, bool keepImage, const Log& log,
                  const std::string& label, bool warm) {
    Timing t;
    if (warm) warmUp(r, s, poses.at(0));
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const double ms = timeOne(r, s, poses[i], t, keepImage);
        log("\r  %-34s frame %zu/%zu  %8.1f ms", label.c_str(), i + 1, poses.size(), ms);
    }
    log("\n");
    finish(t);
    return t;
}

void writeIfAsked(const Options& o, const std::string& name, const Image& img) {
    if (o.images.empty() || img.width == 0) return;
    fs::create_directories(o.images);
    writeImage((fs::path(o.images) / (name + ".png")).string(), img);
}

std::ofstream openCsv(const std::string& path) {
    std::ofstream f(path);
    if (!f) throw InputError(path + ": cannot write the CSV");
    return f;
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

} // namespace halo::bench
