// Each upgrader of scene and preset files on its own (SceneMigrations.h): what it changes, what
// it leaves, and what it refuses. tests/test_scene_versions.cpp checks the chain on whole files.
#include <gtest/gtest.h>

#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/SceneMigrations.h"

using namespace halo;
using namespace halo::migrate;

namespace {

struct Runner {
    std::vector<std::string> warnings;
    Upgrade u{"old.json", &warnings};
};

json step(Step s, json doc, Runner& run) {
    s(doc, run.u);
    return doc;
}
json step(Step s, const json& doc) {
    Runner run;
    return step(s, doc, run);
}

TEST(SceneMigrations, Scene1DropsTheHalosVersion1DidNotRead) {
    Runner run;
    const json out = step(scene1, json::parse(R"({"halos": [{}], "haloSettings": {"N": 5}, "output": {"width": 80}})"), run);
    EXPECT_FALSE(out.contains("halos"));
    EXPECT_EQ(out["haloSettings"], json::parse(R"({"referenceSize": 512})"));  // not the output's 80
    EXPECT_EQ(out["output"]["width"], 80);
    ASSERT_EQ(run.warnings.size(), 2u);
    EXPECT_EQ(run.warnings[0], "old.json: $.halos: unknown key (ignored)");
    EXPECT_EQ(step(scene1, json::object())["haloSettings"]["referenceSize"], 512);
}

TEST(SceneMigrations, Scene2PutsWidthsAtTheSavedOutputSize) {
    EXPECT_EQ(step(scene2, json::parse(R"({"output": {"width": 800, "height": 300}})"))["haloSettings"]["referenceSize"], 300);
    EXPECT_EQ(step(scene2, json::parse(R"({"output": {"height": 300}, "haloSettings": {"N": 2}})"))["haloSettings"],
              json::parse(R"({"N": 2, "referenceSize": 300})"));
    EXPECT_EQ(step(scene2, json::object())["haloSettings"]["referenceSize"], 512);  // the default size
    EXPECT_EQ(step(scene2, json::parse(R"({"haloSettings": {"referenceSize": 0}})"))["haloSettings"]["referenceSize"], 0);
    // Values of the wrong type stay for the reader to refuse with their path.
    EXPECT_EQ(step(scene2, json::parse(R"({"haloSettings": 3})"))["haloSettings"], 3);
    EXPECT_EQ(step(scene2, json::parse(R"({"output": {"width": "wide"}})"))["haloSettings"]["referenceSize"], 512);
}

TEST(SceneMigrations, FourHalosAtMostBeforeGroups) {
    for (Step s : {scene6, preset4}) {
        const json four = json::parse(R"({"halos": [{}, {}, {}, {}]})");
        EXPECT_EQ(step(s, four), four);
        try {
            step(s, json::parse(R"({"halos": [{}, {}, {}, {}, {}]})"));
            ADD_FAILURE() << "five halos accepted";
        } catch (const InputError& e) {
            EXPECT_STREQ(e.what(), "old.json: $.halos: 5 halos; at most 4 in a file of this version");
        }
    }
}

TEST(SceneMigrations, Scene8MakesThreeSeedSubstepsOne) {
    EXPECT_EQ(step(scene8, json::parse(R"({"render": {"seedSubsteps": 3}})"))["render"]["seedSubsteps"], 1);
    EXPECT_EQ(step(scene8, json::parse(R"({"render": {"seedSubsteps": 2}})"))["render"]["seedSubsteps"], 2);
    EXPECT_EQ(step(scene8, json::parse(R"({"render": {"seedSubsteps": 3.5}})"))["render"]["seedSubsteps"], 3.5);
    EXPECT_EQ(step(scene8, json::object()), json::object());
}

TEST(SceneMigrations, Scene10KeepsOlderFilesWithoutSurfaceSubsamples) {
    EXPECT_EQ(step(scene10, json::object())["render"]["surfaceSubsamples"], 1);
    EXPECT_EQ(step(scene10, json::parse(R"({"render": {"surfaceSubsamples": 2}})"))["render"]["surfaceSubsamples"], 2);
    EXPECT_EQ(step(scene10, json::parse(R"({"render": true})"))["render"], true);
}

TEST(SceneMigrations, AlphaOfOlderHalosWithoutIt) {
    for (Step s : {scene11, preset5}) {
        const json out = step(s, json::parse(R"({"halos": [{}, {"alpha": 4}, 7]})"));
        EXPECT_EQ(out["halos"][0]["alpha"], 0.125);
        EXPECT_EQ(out["halos"][1]["alpha"], 4);
        EXPECT_EQ(out["halos"][2], 7);
        EXPECT_EQ(step(s, json::object()), json::object());
    }
}

TEST(SceneMigrations, Scene14ReadsOlderFilesLinear) {
    EXPECT_EQ(step(scene14, json::object())["render"]["reconstruction"], "linear");
    EXPECT_EQ(step(scene14, json::parse(R"({"render": {"reconstruction": "auto"}})"))["render"]["reconstruction"], "auto");
}

// Files before version 17 (presets before 7) keep a generation every M slices; one that says
// otherwise (hand-written) keeps what it says.
TEST(SceneMigrations, Scene16AndPreset6KeepMSlices) {
    for (Step st : {scene16, preset6}) {
        EXPECT_EQ(step(st, json::object())["haloSettings"]["generations"], 0);
        EXPECT_EQ(step(st, json::parse(R"({"haloSettings": {"M": 2, "generations": 64}})"))["haloSettings"]["generations"], 64);
    }
}

// The steps that only count the version up leave a file as it is, and the chain ends at the
// current version.
TEST(SceneMigrations, ChainEndsAtTheCurrentVersion) {
    ASSERT_EQ(sceneSteps().size(), std::size_t(kSceneVersion - 1));
    ASSERT_EQ(presetSteps().size(), std::size_t(kPresetVersion - 1));
    const json rich = json::parse(R"({"render": {"seedSubsteps": 3, "surfaceSubsamples": 2, "reconstruction": "auto"},
        "output": {"width": 64, "height": 64}, "haloSettings": {"referenceSize": 64}, "halos": [{"alpha": 1}]})");
    for (int v = 3; v < kSceneVersion; ++v) {
        json doc = rich;
        Runner run;
        upgrade(doc, v, sceneSteps(), run.u);
        EXPECT_EQ(doc["version"], kSceneVersion);
        doc.erase("version");
        json expected = rich;
        if (v <= 8) expected["render"]["seedSubsteps"] = 1;
        if (v <= 16) expected["haloSettings"]["generations"] = 0;  // every step before 17 sets it (scene16)
        EXPECT_EQ(doc, expected) << "from version " << v;
    }
    json current = rich;
    Runner run;
    upgrade(current, kSceneVersion, sceneSteps(), run.u);
    EXPECT_EQ(current, rich);  // nothing to do
}

} // namespace
