// Old scene and preset files (tests/scene-versions, one or more a version) load to the scene they
// loaded to before the reader was made to upgrade them step by step: each is read and written
// back at the current version, with the warnings, and compared with the text the reader of
// b46696c (the last with the migrations inline) gave, committed in expected/. A changed upgrader
// or reader that changes how an old file loads fails here.
// HALO_UPDATE_SCENE_VERSIONS=1 writes expected/ instead (only for a change meant to alter it).
#include <gtest/gtest.h>

#include "halo/Error.h"
#include "halo/SceneIO.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace halo;
namespace fs = std::filesystem;

namespace {

const fs::path kDir = fs::path(HALO_SOURCE_DIR) / "tests" / "scene-versions";

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

// The scene (or preset) as the current version writes it, then its warnings, sorted (the order
// in which keys are visited is not what is compared).
std::string loaded(const fs::path& file) {
    const std::string name = file.filename().string();
    ReadReport r;
    std::string out = name.starts_with("preset") ? presetToJson(presetFromJson(slurp(file), name, &r))
                                                 : sceneToJson(sceneFromJson(slurp(file), name, "", &r));
    std::sort(r.warnings.begin(), r.warnings.end());
    for (const auto& w : r.warnings) out += "warning: " + w + "\n";
    return out;
}

// "" when equal, else the first line that differs, now and before.
std::string firstDifference(const std::string& now, const std::string& before) {
    std::istringstream a(now), b(before);
    std::string la, lb;
    for (int n = 1;; ++n) {
        const bool ha = bool(std::getline(a, la)), hb = bool(std::getline(b, lb));
        if (!ha && !hb) return "";
        if (ha != hb || la != lb)
            return "line " + std::to_string(n) + ": now '" + (ha ? la : "(end)") + "', before '" + (hb ? lb : "(end)") + "'";
    }
}

std::vector<fs::path> fixtures() {
    std::vector<fs::path> all;
    for (const auto& e : fs::directory_iterator(kDir))
        if (e.path().extension() == ".json") all.push_back(e.path());
    std::sort(all.begin(), all.end());
    return all;
}

TEST(SceneVersions, OldFilesLoadAsBefore) {
    const bool update = std::getenv("HALO_UPDATE_SCENE_VERSIONS") != nullptr;
    const auto all = fixtures();
    ASSERT_GE(all.size(), 20u);
    for (const auto& f : all) {
        const fs::path expected = kDir / "expected" / (f.stem().string() + ".txt");
        const std::string now = loaded(f);
        if (update) {
            std::ofstream(expected, std::ios::binary) << now;
            continue;
        }
        ASSERT_TRUE(fs::exists(expected)) << expected << " missing (HALO_UPDATE_SCENE_VERSIONS=1 makes it)";
        EXPECT_EQ(firstDifference(now, slurp(expected)), "") << f.filename() << " loads to another scene than before";
    }
}

// Every older version has a file here, so a new version's upgrader is covered by the test above
// as soon as the version before it has a fixture.
TEST(SceneVersions, EveryOlderVersionHasAFile) {
    std::set<std::string> names;
    for (const auto& f : fixtures()) names.insert(f.filename().string());
    auto has = [&](const std::string& prefix) {
        return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return n.starts_with(prefix); });
    };
    for (int v = 1; v <= kSceneVersion; ++v) {
        const std::string p = "scene-v" + std::string(v < 10 ? "0" : "") + std::to_string(v);
        EXPECT_TRUE(has(p)) << "no " << p << "*.json in " << kDir;
    }
    for (int v : {1, 3, 4, 5, kPresetVersion}) EXPECT_TRUE(has("preset-v" + std::to_string(v)));
}

} // namespace
