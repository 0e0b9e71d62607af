// The shaders as programs: every feature of the slab program compiles on its own and all
// together, for one and sixteen halos, with nothing in the info logs; every uniform the slab
// declares is used by some variant; a uniform set by a name the program lacks fails; the program
// cache keeps to its bound; after the studio's warm-up an edit compiles nothing.
#include "TestUtil.h"

#include "gl/ShaderLibrary.h"
#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"
#include "halo/WarmPrograms.h"
#include "pipeline/SlabVariant.h"
#include "pipeline/Uniforms.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <set>

namespace {

using namespace halo;
using pipeline::SlabVariant;

// Mesa's shader cache answers a program it has compiled before without compiling it, and then
// without its info log: the warnings would pass unseen on a second run. Set before the context.
const bool kNoShaderCache = [] {
    setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
    setenv("MESA_GLSL_CACHE_DISABLE", "true", 1);
    return true;
}();

// A slab variant with halos on every channel of `groups` groups (emissive, so every channel
// seeds) or without halos.
SlabVariant baseVariant(int groups, bool halos) {
    SlabVariant v;
    v.groups = groups;
    v.halos = halos;
    if (halos) v.emissiveMask = (1 << (4 * groups)) - 1;
    return v;
}

std::string describe(const SlabVariant& v) {
    std::string s = v.vertexShader();
    for (const std::string& d : v.defines()) s += " " + d;
    return s;
}

// The names of prog's active uniforms, array names without their "[0]".
std::set<std::string> activeUniforms(GLuint prog) {
    GLint n = 0, len = 0;
    glGetProgramiv(prog, GL_ACTIVE_UNIFORMS, &n);
    glGetProgramiv(prog, GL_ACTIVE_UNIFORM_MAX_LENGTH, &len);
    std::set<std::string> out;
    for (GLint i = 0; i < n; ++i) {
        std::string name(std::size_t(std::max(len, 1)), '\0');
        GLsizei got = 0;
        glGetActiveUniformName(prog, GLuint(i), len, &got, name.data());
        name.resize(std::size_t(got));
        if (const auto b = name.find('['); b != std::string::npos) name.resize(b);
        out.insert(name);
    }
    return out;
}

// Every slab variant the compile test builds: the base, each feature alone, all together; with
// halos for one and four groups (one and sixteen halos), and without halos.
std::vector<std::pair<std::string, SlabVariant>> everyFeature() {
    std::vector<std::pair<std::string, SlabVariant>> out;
    for (const bool halos : {false, true})
        for (const int groups : {1, kMaxHaloGroups}) {
            if (!halos && groups > 1) continue;
            const std::string where = halos ? std::to_string(4 * groups) + " halos" : "no halos";
            SlabVariant all = baseVariant(groups, halos);
            out.push_back({"base, " + where, all});
            for (const auto& sw : pipeline::slabFeatureSwitches(groups)) {
                SlabVariant v = baseVariant(groups, halos);
                sw.on(v);
                sw.on(all);
                out.push_back({sw.name + ", " + where, v});
            }
            out.push_back({"every feature, " + where, all});
        }
    return out;
}

} // namespace

// Fails on any compile or link error and on any warning in the info logs (lastLog: the compile
// and link logs of the last program compiled). Metric: the number of variants that fail or warn;
// threshold 0.
TEST(SlabShaders, EveryFeatureCompilesAloneAndTogetherWithoutWarnings) {
    test::renderer();  // the context
    gl::ShaderLibrary lib;
    int failed = 0, compiled = 0;
    for (const auto& [name, v] : everyFeature()) {
        const int before = lib.compiledPrograms();
        try {
            lib.program(v.vertexShader(), "slab.frag", v.defines());
        } catch (const std::exception& e) {
            ADD_FAILURE() << name << " (" << describe(v) << "): " << e.what();
            ++failed;
            continue;
        }
        if (lib.compiledPrograms() == before) continue;  // the same defines as an earlier one
        ++compiled;
        if (!lib.lastLog().empty()) {
            ADD_FAILURE() << name << " (" << describe(v) << ") compiled with a log:\n" << lib.lastLog();
            ++failed;
        }
    }
    EXPECT_EQ(failed, 0);
    // Each switch makes a program of its own: a switch whose defines change nothing tests nothing.
    EXPECT_GE(compiled, 2 * int(pipeline::slabFeatureSwitches(1).size()));
}

// A uniform the slab declares that no variant uses is dead: set or not, it changes nothing.
// Metric: declared uniforms (slab.frag and its includes) active in none of the compile test's
// variants; threshold 0.
TEST(SlabShaders, EveryDeclaredUniformIsUsedBySomeVariant) {
    test::renderer();
    gl::ShaderLibrary lib;
    std::set<std::string> used;
    for (const auto& [name, v] : everyFeature())
        for (const std::string& u : activeUniforms(lib.program(v.vertexShader(), "slab.frag", v.defines())))
            used.insert(u);
    const std::string src = gl::ShaderLibrary::source("slab.frag");
    static const std::regex decl(R"(\buniform\s+\w+\s+(\w+)\s*[\[;=])");
    std::set<std::string> declared;
    for (std::sregex_iterator it(src.begin(), src.end(), decl), end; it != end; ++it) declared.insert((*it)[1]);
    EXPECT_GT(declared.size(), 30u);  // the pattern finds the declarations
    std::vector<std::string> dead;
    for (const std::string& d : declared)
        if (!used.count(d)) dead.push_back(d);
    EXPECT_TRUE(dead.empty()) << "declared in slab.frag but used by no variant: " << ::testing::PrintToString(dead);
}

// With the checks on (the tests' environment, debug builds), a name the program does not declare
// throws, naming it; a declared one its variant leaves out (uFocus without FOCUS) does not.
TEST(SlabShaders, UniformSetByAMissingNameFails) {
    test::renderer();
    gl::ShaderLibrary lib;
    const SlabVariant v = baseVariant(1, true);
    const GLuint prog = lib.program(v.vertexShader(), "slab.frag", v.defines());
    const bool was = gl::uniformChecks();
    gl::setUniformChecks(true);
    const pipeline::Uniforms u{prog};
    EXPECT_NO_THROW(u.f("uStep", 0.5));
    EXPECT_NO_THROW(u.v4s("uFocusTransition", {glm::vec4(0)}));  // declared under FOCUS, off here
    try {
        u.f("uSteps", 0.5);
        ADD_FAILURE() << "a misspelt uniform was accepted";
    } catch (const RenderError& e) {
        EXPECT_NE(std::string(e.what()).find("uSteps"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("slab.frag"), std::string::npos) << e.what();
    }
    gl::setUniformChecks(false);
    EXPECT_NO_THROW(u.f("uSteps", 0.5));  // release builds: GL's no-op
    gl::setUniformChecks(was);
}

// Metric: programs cached after kCacheBound + 8 distinct ones; threshold kCacheBound. The most
// recently used stay (asked again, nothing compiles), the least recently used went.
TEST(ShaderLibrary, ProgramCacheKeepsItsBoundLeastRecentlyUsedFirst) {
    test::renderer();
    gl::ShaderLibrary lib;
    const int n = int(gl::ShaderLibrary::kCacheBound) + 8;
    auto ask = [&](int i) { return lib.program("fullscreen.vert", "final.frag", {"UNUSED_" + std::to_string(i)}); };
    for (int i = 0; i < n; ++i) {
        ask(i);
        ask(0);  // kept in use: never the least recently used
    }
    EXPECT_EQ(lib.cachedPrograms(), gl::ShaderLibrary::kCacheBound);
    EXPECT_EQ(lib.compiledPrograms(), n);
    ask(n - 1);
    ask(0);
    EXPECT_EQ(lib.compiledPrograms(), n);  // both still cached
    ask(1);                                // among the first to go
    EXPECT_EQ(lib.compiledPrograms(), n + 1);
}

// Issue 37, "No compile while dragging": beta's power by squaring is a uniform, so a drag of beta
// compiles at most the two forms of the edge term (a whole beta, another), both in the first two
// frames here. Metric: programs compiled during a drag of beta over 1..64 in 64 whole steps and
// 64 logarithmic ones (the widget's scale); threshold 0 (a literal power compiled one a whole
// number: 63).
TEST(SlabShaders, NoProgramCompiledDuringABetaDrag) {
    const auto v = std::make_shared<Volume>(test::makeSpheres({32, 32, 32}));
    Scene s = test::sceneFor(*v, 40, 40);
    s.halos = {HaloParams{}};
    Renderer& r = test::renderer();
    r.setVolume(v);
    s.halos[0].beta = 1;
    r.render(s, s.width, s.height);
    s.halos[0].beta = 1.5;
    using Clock = std::chrono::steady_clock;
    auto ms = [](Clock::time_point a) { return std::chrono::duration<double, std::milli>(Clock::now() - a).count(); };
    const auto t0 = Clock::now();
    const int warm = r.render(s, s.width, s.height).programs;  // compiles the other form
    r.readImage();
    const double compileFrame = ms(t0);
    int last = warm;
    std::vector<double> frames;
    for (int i = 0; i < 128; ++i) {
        s.halos[0].beta = i < 64 ? 1.0 + i : std::pow(64.0, (i - 64) / 63.0);
        const auto t = Clock::now();
        last = r.render(s, s.width, s.height).programs;
        r.readImage();
        frames.push_back(ms(t));
    }
    std::sort(frames.begin(), frames.end());
    // What a compile costs a frame here, the link and llvmpipe's code generation at the first
    // draw (Mesa's shader cache off in this binary): printed, not a bound (the machine is shared).
    std::printf("[metric] a frame that compiles the slab program %.0f ms, a drag frame %.1f ms (median)\n",
                compileFrame, frames[frames.size() / 2]);
    std::printf("[metric] programs compiled during the beta drag: %d\n", last - warm);
    EXPECT_EQ(last - warm, 0);
}

// Issue 37, "no program compiled after the scene's first frame": the studio's warm-up
// (RenderService::warmIdle: warmPrograms after a preview and after a full frame) leaves nothing
// to compile for a beta drag, a type switch and back, or any built-in template, at the preview's
// size or the view's. Metric: programs compiled (FrameStats::programs) over those edits' frames
// after the warm-up; threshold 0 (without the templates' warm-up the template changes compiled
// 36 here). Also: the warm-up fits the program cache with the first frames' programs.
TEST(WarmPrograms, NothingCompiledAfterTheWarmUpForADragASwitchOrATemplate) {
    const auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Scene s = test::sceneFor(*v, 128, 96);
    applyPreset(s, builtinPreset("dark-depth-halo"));
    s.halos.at(0).beta = 1.0;
    s.halos[0].alpha = 1.0;
    Renderer& r = test::renderer();
    r.setVolume(v);
    auto preview = [&](const Scene& sc) {
        const PreviewFrame p = previewFrame(sc, sc.width, sc.height, 4);
        return r.render(p.scene, p.width, p.height).programs;
    };
    preview(s);  // the first frames, as the studio shows them
    const int first = r.render(s, s.width, s.height).programs;
    const PreviewFrame p = previewFrame(s, s.width, s.height, 4);
    warmPrograms(r, p.scene, p.width, p.height);
    const int warm = warmPrograms(r, s, s.width, s.height);
    std::printf("[metric] programs warmed after the first frames: %d (cache bound %zu)\n", warm - first,
                gl::ShaderLibrary::kCacheBound);
    EXPECT_LE(std::size_t(warm - first) + 10, gl::ShaderLibrary::kCacheBound);  // with the first frames' (about ten)
    int last = warm;
    auto compiled = [&](int programs, const std::string& what) {
        EXPECT_EQ(programs - last, 0) << what;
        last = programs;
    };
    for (int k = 1; k <= 16; ++k) {  // through whole numbers and between them, as a drag gives
        s.halos[0].beta = 1.0 + 63.0 * k / 16.0 - (k % 2 ? 0.5 : 0.0);
        compiled(preview(s), "beta " + std::to_string(s.halos[0].beta));
    }
    compiled(r.render(s, s.width, s.height).programs, "the full frame after the beta drag");
    s.halos[0].beta = 1.0;
    for (int k = 0; k < 2; ++k) {
        s.halos[0].type = s.halos[0].type == HaloType::Emissive ? HaloType::Occlusive : HaloType::Emissive;
        compiled(preview(s), "type switch, preview");
        compiled(r.render(s, s.width, s.height).programs, "type switch, full frame");
    }
    const Scene loaded = s;
    for (const std::string& name : builtinPresetNames()) {
        Scene t = loaded;
        applyPreset(t, builtinPreset(name));
        compiled(preview(t), "template " + name + ", preview");
        compiled(r.render(t, t.width, t.height).programs, "template " + name + ", full frame");
    }
    std::printf("[metric] programs compiled after the warm-up: %d\n", last - warm);
    // What the studio's warm-up costs again after a new scene state when it has nothing left to
    // compile (printed: the shared machine's time is no bound).
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(warmPrograms(r, s, s.width, s.height) - last, 0);
    std::printf("[metric] a warm-up with nothing to compile: %.0f ms\n",
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
}

// The warm-up yields: asked to stop while its first frame renders, it ends there (between two
// chunks), having finished no frame.
TEST(WarmPrograms, StopsWhenAFrameIsAskedFor) {
    const auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Scene s = test::sceneFor(*v, 64, 64);
    applyPreset(s, builtinPreset("dark-depth-halo"));
    Renderer& r = test::renderer();
    r.setVolume(v);
    std::vector<std::vector<std::string>> frames;
    int asks = 0;
    WarmOptions wo;
    wo.features = &frames;
    wo.stop = [&] { return ++asks > 2; };  // before the first frame, before its first chunk, then stop
    warmPrograms(r, s, s.width, s.height, wo);
    EXPECT_EQ(asks, 3);
    EXPECT_TRUE(frames.empty());
    EXPECT_GT(1 + oneEditAway(s).size() + templateScenes(s).size(), 2u);  // there was more to warm
}
