// Presets carry their look (issue 40): a transfer function imported from Slicer keeps its shading
// terms through a halo template, unless the template declares a shading of its own (of the
// built-ins only cartoon, which turns it off); the scene records the import (saved, scene version
// 16) and loses the record where the transfer function becomes one of ours (a new scan's default).
// The all-pairs property on imported scenes is in test_scene_io.cpp
// (SceneIO.TemplatesAppliedInAnyOrderLeaveNothingBehind).
#include <gtest/gtest.h>

#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/SceneSetup.h"
#include "halo/TransferFunctionIO.h"
#include "halo/Volume.h"

using namespace halo;

namespace {

// Slicer 5's .vp.json schema (volumeProperties[].components[]), shading off and lighting terms
// unlike our defaults, so that a template resetting either is seen.
const char* kShadeOffVpJson = R"({"@schema": "https://raw.githubusercontent.com/slicer/slicer/main/Modules/Loadable/VolumeRendering/Resources/Schema/volume-property-schema-v1.0.0.json#",
 "volumeProperties": [{"effectiveRange": [-1000, 700], "interpolationType": "linear", "independentComponents": true,
  "components": [{"componentWeight": 1.0, "shade": false,
   "lighting": {"ambient": 0.3, "diffuse": 0.6, "specular": 0.1, "specularPower": 12},
   "disableGradientOpacity": true, "scalarOpacityUnitDistance": 1.0,
   "scalarOpacity": {"type": "piecewiseFunction", "points": [{"x": -1000, "y": 0}, {"x": 100, "y": 0}, {"x": 700, "y": 0.8}]},
   "rgbTransferFunction": {"type": "colorTransferFunction", "points": [{"x": -1000, "color": [0, 0, 0]}, {"x": 700, "color": [1, 0.9, 0.8]}]}}]}]}
)";

Volume huCube() {
    Volume v({8, 8, 8}, VoxelType::Int16);
    for (int k = 0; k < 8; ++k)
        for (int j = 0; j < 8; ++j)
            for (int i = 0; i < 8; ++i) v.setValue(i, j, k, i < 4 ? -1000 : 700);
    v.modality = "CT";
    v.updateStatistics();
    return v;
}

// A scene with the .vp.json above imported.
Scene importedScene(const Volume& v) {
    const auto presets = parseTransferFunctions(kShadeOffVpJson, TransferFunctionFormat::SlicerVpJson, "look.vp.json");
    Scene s;
    applyTransferFunction(presets.at(0), v, s, nullptr, "/cases/look.vp.json");
    return s;
}

} // namespace

// Every built-in template on a scene with the import: the transfer function, the lighting and
// the record exactly as the import left them; shading off as the import has it, cartoon's off by
// its own declaration. On a preset with shading on, cartoon turns it off and the next template
// back on. Without an import, a template still sets the default (on).
TEST(TemplateImports, TemplatesKeepTheImportedTransferFunctionAndShading) {
    const Volume v = huCube();
    const Scene imported = importedScene(v);
    ASSERT_EQ(imported.transferFunctionImport, (TransferFunctionImport{"look", "look.vp.json", false}));
    ASSERT_FALSE(imported.render.shading);
    ASSERT_EQ(imported.render.lighting, (Lighting{0.3, 0.6, 0.1, 12}));
    for (const auto& name : builtinPresetNames()) {
        const HaloPreset p = builtinPreset(name);
        Scene s = imported;
        applyPreset(s, p);
        EXPECT_TRUE(s.transferFunction == imported.transferFunction) << name;
        EXPECT_EQ(s.render.lighting, imported.render.lighting) << name;
        EXPECT_EQ(s.transferFunctionImport, imported.transferFunctionImport) << name;
        EXPECT_FALSE(s.render.shading) << name;
        EXPECT_EQ(p.hasShading, name == "cartoon") << name << ": the templates that declare a shading are listed in docs/transfer-functions.md";
    }
    Scene on = imported;
    on.transferFunctionImport.shading = true;
    on.render.shading = true;
    applyPreset(on, builtinPreset("cartoon"));
    EXPECT_FALSE(on.render.shading);
    applyPreset(on, builtinPreset("dark-depth-halo"));
    EXPECT_TRUE(on.render.shading);
    Scene ours;
    ours.render.shading = false;
    applyPreset(ours, builtinPreset("dark-depth-halo"));
    EXPECT_TRUE(ours.render.shading);
}

// The status line's clause: what was kept (the lighting and shading of Slicer's formats, which
// carry both; ParaView's carry neither), and a template's own shading where it differs.
TEST(TemplateImports, KeptByTemplateSaysWhatWasKept) {
    const Scene imported = importedScene(huCube());
    EXPECT_EQ(keptByTemplate(imported, builtinPreset("dark-depth-halo")),
              "kept the imported transfer function 'look' (look.vp.json), its lighting and its shading (off)");
    Scene on = imported;
    on.transferFunctionImport.shading = true;
    EXPECT_EQ(keptByTemplate(on, builtinPreset("cartoon")),
              "kept the imported transfer function 'look' (look.vp.json) and its lighting; shading off, as the template sets it");
    on.transferFunctionImport.shading.reset();
    EXPECT_EQ(keptByTemplate(on, builtinPreset("dark-depth-halo")), "kept the imported transfer function 'look' (look.vp.json)");
    EXPECT_EQ(keptByTemplate(on, builtinPreset("cartoon")),
              "kept the imported transfer function 'look' (look.vp.json); shading off, as the template sets it");
    EXPECT_EQ(keptByTemplate(Scene{}, builtinPreset("cartoon")), "");
}

// Saved and read back exactly (scene version 16); a version 15 file has no record; a record
// without a name is refused naming the field.
TEST(TemplateImports, TheRecordIsSaved) {
    const Scene s = importedScene(huCube());
    const Scene back = sceneFromJson(sceneToJson(s), "scene.json");
    EXPECT_EQ(back.transferFunctionImport, s.transferFunctionImport);
    EXPECT_TRUE(back == s);
    Scene noShade = s;
    noShade.transferFunctionImport.shading.reset();
    EXPECT_EQ(sceneFromJson(sceneToJson(noShade), "scene.json").transferFunctionImport, noShade.transferFunctionImport);
    const Scene old = sceneFromJson(R"({"format": "halo-studio-scene", "version": 15,
        "transferFunction": {"points": [{"pos": 0, "rgba": [0, 0, 0, 0]}, {"pos": 1, "rgba": [1, 1, 1, 1]}]}})", "v15.json");
    EXPECT_FALSE(old.transferFunctionImport.any());
    try {
        sceneFromJson(R"({"format": "halo-studio-scene", "version": 16,
            "transferFunction": {"points": [{"pos": 0, "rgba": [0, 0, 0, 0]}], "imported": {"file": "a.xml"}}})", "bad.json");
        FAIL() << "a record without a name was read";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "bad.json: $.transferFunction.imported.name: missing");
    }
}

// A scan opened with a scene's style gets its own default transfer function, and no record of an
// import that was for another volume.
TEST(TemplateImports, ADefaultTransferFunctionClearsTheRecord) {
    const Volume v = huCube();
    Scene s = importedScene(v);
    ReadReport given;  // no transfer function given: completeScene sets the default
    completeScene(s, given, v);
    EXPECT_TRUE(s.transferFunction == defaultTransferFunction(v));
    EXPECT_FALSE(s.transferFunctionImport.any());
}
