// The upgraders of scene and preset files (SceneMigrations.h), one version at a time. Each
// touches only what its version changed and leaves values of the wrong type as they are, for
// the reader to refuse with their path.
#include "halo/SceneMigrations.h"

#include "halo/Error.h"
#include "halo/Halo.h"
#include "halo/SceneIO.h"

#include <algorithm>

namespace halo::migrate {

void Upgrade::fail(const std::string& path, const std::string& msg) const {
    throw InputError(origin + ": " + path + ": " + msg);
}
void Upgrade::warn(const std::string& path, const std::string& msg) const {
    if (warnings) warnings->push_back(origin + ": " + path + ": " + msg);
}

namespace {

// The object at doc[key], made when absent; null when doc[key] is something else (the reader
// refuses it).
json* objectAt(json& doc, const char* key) {
    if (!doc.contains(key)) doc[key] = json::object();
    json& o = doc[key];
    return o.is_object() ? &o : nullptr;
}

void setDefault(json& doc, const char* object, const char* key, const json& value) {
    if (json* o = objectAt(doc, object); o && !o->contains(key)) (*o)[key] = value;
}

// Files before scene version 7 (preset version 5) were written with at most four halos.
constexpr std::size_t kMaxHalosBeforeGroups = 4;

void atMostFourHalos(json& doc, const Upgrade& u) {
    const auto it = doc.find("halos");
    if (it != doc.end() && it->is_array() && it->size() > kMaxHalosBeforeGroups)
        u.fail("$.halos", std::to_string(it->size()) + " halos; at most " + std::to_string(kMaxHalosBeforeGroups) +
                              " in a file of this version");
}

// The exponent on the gradient magnitude of a halo without "alpha" before scene version 12
// (preset version 6), the default then (HaloParams::alpha says why it changed).
constexpr double kAlphaBeforeVersion12 = 0.125;

void alphaWhenAbsent(json& doc) {
    const auto it = doc.find("halos");
    if (it == doc.end() || !it->is_array()) return;
    for (json& h : *it)
        if (h.is_object() && !h.contains("alpha")) h["alpha"] = kAlphaBeforeVersion12;
}

void nothing(json&, const Upgrade&) {}

} // namespace

void scene1(json& doc, const Upgrade& u) {
    // Version 1 read neither key: as then, they are ignored with a warning. Its halo settings
    // were the defaults, widths at the default size (not at the output size version 2 implies).
    for (const char* k : {"halos", "haloSettings"})
        if (doc.contains(k)) {
            u.warn(std::string("$.") + k, "unknown key (ignored)");
            doc.erase(k);
        }
    doc["haloSettings"] = {{"referenceSize", kDefaultReferenceSize}};
}

void scene2(json& doc, const Upgrade&) {
    // Version 2 had halo widths in frame pixels: at its saved output size (the scene's default
    // size when it has none) the look is the same. A bad size is left to the reader to refuse.
    int w = 512, h = 512;
    if (const auto o = doc.find("output"); o != doc.end() && o->is_object()) {
        if (const auto x = o->find("width"); x != o->end() && x->is_number_integer()) w = x->get<int>();
        if (const auto y = o->find("height"); y != o->end() && y->is_number_integer()) h = y->get<int>();
    }
    setDefault(doc, "haloSettings", "referenceSize", std::min(w, h));
}

void scene6(json& doc, const Upgrade& u) { atMostFourHalos(doc, u); }

void scene8(json& doc, const Upgrade&) {
    // The seed crossings of version 9 find the contours three seed samples were for (SceneIO.h).
    const auto r = doc.find("render");
    if (r == doc.end() || !r->is_object()) return;
    const auto s = r->find("seedSubsteps");
    if (s != r->end() && s->is_number_integer() && s->get<long long>() == 3) *s = 1;
}

void scene10(json& doc, const Upgrade&) { setDefault(doc, "render", "surfaceSubsamples", 1); }

void scene11(json& doc, const Upgrade&) { alphaWhenAbsent(doc); }

void scene14(json& doc, const Upgrade&) { setDefault(doc, "render", "reconstruction", "linear"); }

// Before scene version 17 (preset version 7) a generation came every M slices: such a file keeps
// that cadence (haloSettings.generations 0), and so its look.
namespace {
void generationsEveryMSlices(json& doc) { setDefault(doc, "haloSettings", "generations", 0); }
} // namespace

void scene16(json& doc, const Upgrade&) { generationsEveryMSlices(doc); }

void preset4(json& doc, const Upgrade& u) { atMostFourHalos(doc, u); }

void preset5(json& doc, const Upgrade&) { alphaWhenAbsent(doc); }

void preset6(json& doc, const Upgrade&) { generationsEveryMSlices(doc); }

std::span<const Step> sceneSteps() {
    static constexpr Step steps[] = {scene1,  scene2,  nothing, nothing, nothing, scene6,  nothing,
                                     scene8,  nothing, scene10, scene11, nothing, nothing, scene14, nothing,
                                     scene16, nothing};
    static_assert(std::size(steps) == kSceneVersion - 1, "a scene version without its upgrader");
    return steps;
}

std::span<const Step> presetSteps() {
    static constexpr Step steps[] = {nothing, nothing, nothing, preset4, preset5, preset6};
    static_assert(std::size(steps) == kPresetVersion - 1, "a preset version without its upgrader");
    return steps;
}

void upgrade(json& doc, int version, std::span<const Step> steps, const Upgrade& u) {
    for (int v = version; v <= int(steps.size()); ++v) {
        steps[std::size_t(v - 1)](doc, u);
        doc["version"] = v + 1;
    }
}

} // namespace halo::migrate
