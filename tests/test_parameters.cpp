// The parameter table (Parameters.h): consistent in itself, the docs' list made from it, the
// reader refusing what lies outside each range with the file and the field, and the plan
// clamping to the same range.
#include <gtest/gtest.h>

#include "halo/DemoVolume.h"
#include "halo/Error.h"
#include "halo/FramePlan.h"
#include "halo/FrameSetup.h"
#include "halo/Parameters.h"
#include "halo/SceneIO.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

using namespace halo;
using nlohmann::json;

namespace {

TEST(Parameters, DocsListMatchesTheTable) {
    std::ifstream f(std::filesystem::path(HALO_SOURCE_DIR) / "docs" / "parameters.md");
    std::ostringstream s;
    s << f.rdbuf();
    const std::string doc = s.str();
    const auto begin = doc.find("<!-- parameters begin");
    const auto end = doc.find("<!-- parameters end -->");
    ASSERT_NE(begin, std::string::npos);
    ASSERT_NE(end, std::string::npos);
    const auto first = doc.find('\n', begin) + 1;
    EXPECT_EQ(doc.substr(first, end - first), parametersMarkdown())
        << "docs/parameters.md differs from the table: bash scripts/parameters-doc.sh remakes it";
}

TEST(Parameters, TableIsConsistent) {
    std::set<std::string> paths;
    for (const Param* p : allParams()) {
        SCOPED_TRACE(p->path());
        EXPECT_TRUE(paths.insert(p->path()).second) << "declared twice";
        EXPECT_GT(std::string(p->label).size(), 0u);
        EXPECT_GT(std::string(p->tooltip).size(), 0u);
        if (p->kind == ParamKind::Boolean || p->kind == ParamKind::Choice) continue;
        EXPECT_LT(p->lo, p->hi);
        // A default outside the range is a word a file writes instead ("auto").
        const bool word = p->defaultText && p->defaultText[0] == '"';
        if (!word && p->kind != ParamKind::Vector) {
            EXPECT_GE(p->def, p->lo);
            EXPECT_LE(p->def, p->hi);
        }
        // The widget's span lies within what a file may hold.
        EXPECT_GE(p->uiLo / p->uiScale, p->lo);
        EXPECT_LE(p->uiHi / p->uiScale, p->hi);
        EXPECT_LT(p->uiLo, p->uiHi);
    }
    EXPECT_EQ(paths.size(), allParams().size());
}

// A current-version scene with `value` at the parameter's place (the first halo, its first
// direction range), and the JSON path the reader names.
std::pair<std::string, std::string> sceneWith(const Param& p, const json& value) {
    json doc = {{"format", kSceneFormat}, {"version", kSceneVersion}};
    std::string path = "$";
    json* o = &doc;
    std::string obj = p.object;
    for (std::size_t at = 0; at <= obj.size();) {
        std::size_t dot = obj.find('.', at);
        if (dot == std::string::npos) dot = obj.size();
        std::string part = obj.substr(at, dot - at);
        const bool array = part.ends_with("[]");
        if (array) part.resize(part.size() - 2);
        o = &(*o)[part];
        path += "." + part;
        if (array) {
            o = &(*o)[0];
            path += "[0]";
        }
        at = dot + 1;
    }
    (*o)[p.key] = value;
    // The depth fade's near depth may not lie behind its far one.
    if (std::string(p.key) == "near") (*o)["far"] = 1;
    if (std::string(p.key) == "far") (*o)["near"] = 0;
    return {doc.dump(), path + "." + p.key};
}

std::string errorOf(const std::string& text) {
    try {
        sceneFromJson(text, "figure.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

json valueOf(const Param& p, double x) {
    if (p.kind == ParamKind::Vector) return json::array({x, x, x});
    if (p.kind == ParamKind::Integer) return json(int(x));
    return json(x);
}

TEST(Parameters, ReaderTakesTheRangeAndRefusesTheRestNamingFileAndField) {
    for (const Param* p : allParams()) {
        SCOPED_TRACE(p->path());
        if (p->kind == ParamKind::Boolean || p->kind == ParamKind::Choice) {
            const auto [text, path] = sceneWith(*p, json(42));
            const std::string e = errorOf(text);
            EXPECT_NE(e.find("figure.json: " + path), std::string::npos) << e;
            continue;
        }
        for (double x : {p->lo, p->hi}) {
            if (p->openLo && x == p->lo) continue;
            EXPECT_EQ(errorOf(sceneWith(*p, valueOf(*p, x)).first), "") << "at " << x;
        }
        const double above = p->hi + std::max(1.0, p->hi);
        const double below = p->lo - std::max(1.0, std::abs(p->lo));
        for (double x : {above, below, p->openLo ? p->lo : below}) {
            const auto [text, path] = sceneWith(*p, valueOf(*p, x));
            const std::string e = errorOf(text);
            EXPECT_NE(e.find("figure.json: " + path + (p->kind == ParamKind::Vector ? "[0]" : "") + ": "), std::string::npos)
                << "at " << x << ": " << e;
            EXPECT_NE(e.find("out of range"), std::string::npos) << e;
        }
    }
}

// A scene made in code gets the same bounds from the plan.
TEST(Parameters, PlanClampsToTheTable) {
    const Volume v = makeDemoVolume(32);
    Scene s;
    s.halos = {HaloParams{}};
    s.halos[0].spread = 1.5;
    s.render.seedSubsteps = 40;
    s.haloSettings.spreadingPasses = 16;
    s.haloSettings.referenceSize = 0;
    const FramePlan plan = makeFramePlan(s, v, 64, 64);
    EXPECT_EQ(plan.halos[0].spread, param::kSpread.hi);
    EXPECT_EQ(plan.seedSubsteps, int(param::kSeedSubsteps.hi));
    EXPECT_EQ(haloFieldLayout(s.haloSettings, 64, 64).passes, int(param::kSpreadingPasses.hi));
}

} // namespace
