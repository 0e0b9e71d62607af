// Tiled rendering of large figures (TiledRender.h): tiles are windows of the full image with a
// margin for the halos' reach, so a tiled figure equals the untiled one. Also the window itself
// (GL and CPU), the band-by-band image writer, and layered figures.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "TestUtil.h"
#include "halo/Error.h"
#include "halo/SceneIO.h"
#include "halo/Layers.h"
#include "halo/TiledRender.h"

using namespace halo;

namespace {
Image crop(const Image& img, int x0, int y0, int w, int h) {
    Image out(w, h);
    for (int y = 0; y < h; ++y) std::memcpy(out.at(0, y), img.at(x0, y0 + y), sizeof(float) * 4 * std::size_t(w));
    return out;
}

// The demo with a glow and a dark depth halo, widths set at 96 px: at 150 px high the field
// pixel spans 100/64 frame pixels (alignment 25), so tiles must keep to the field's grid.
Scene tiledScene(const Volume& v, bool perspective) {
    Scene s = test::sceneFor(v, 200, 150);
    applyPreset(s, builtinPreset("depth-and-contour"));
    s.halos.push_back(builtinPreset("cyan-glow").halos.front());
    s.haloSettings.referenceSize = 96;
    if (perspective) {
        s.camera.projection = Projection::Perspective;
        s.camera.fitTight(v.extent(), 200.0 / 150.0, v.displayAxes());
    }
    s.clipping.planes.push_back({{20, 0, 0}, {1, 0, 0.3}, true});
    return s;
}
} // namespace

TEST(Tiles, LayoutKeepsToTheFieldGrid) {
    auto v = std::make_shared<Volume>(makeDemoVolume(32));
    const Scene s = tiledScene(*v, false);
    const TileLayout t = tileLayout(s, 200, 150, 150);
    EXPECT_EQ(t.align, 25);
    EXPECT_EQ(t.margin % t.align, 0);
    EXPECT_EQ(t.core % t.align, 0);
    EXPECT_GE(t.margin, ((1 << haloFieldLayout(s.haloSettings, 200, 150).passes) + 2) * 100 / 64);
    EXPECT_TRUE(t.tiled());
    EXPECT_FALSE(tileLayout(s, 200, 150, 4096).tiled());
    EXPECT_THROW(tileLayout(s, 200, 150, 96), RenderError);  // the reach leaves no core
    Scene plain = s;
    plain.halos.clear();
    EXPECT_EQ(tileLayout(plain, 200, 150, 64).margin, 0);  // no halos: tiles need no margin
}

// A window of the frame renders what the frame has there, on the CPU and in GL.
TEST(Tiles, WindowIsThePartOfTheFrame) {
    auto v = std::make_shared<Volume>(makeDemoVolume(32));
    Scene s = test::sceneFor(*v, 48, 40);
    s.halos.clear();
    const Image full = renderCpuReference(*v, s, 48, 40);
    CpuRenderOptions o;
    o.window = {48, 40, 16, 8};
    const Image part = renderCpuReference(*v, s, 20, 24, o);
    const ImageDifference d = compareImages(part, crop(full, 16, 8, 20, 24));
    EXPECT_LE(d.maxAbs, 1e-6);
    Renderer& r = test::renderer();
    r.setVolume(v);
    r.render(s, 48, 40);
    const Image glFull = r.readImage();
    RenderOptions ro;
    ro.window = o.window;
    r.render(s, 20, 24, ro);
    EXPECT_LE(compareImages(r.readImage(), crop(glFull, 16, 8, 20, 24)).maxAbs, 1.0 / 255.0);
    ro.window = {48, 40, 40, 30};
    EXPECT_THROW(r.render(s, 20, 24, ro), RenderError);  // outside the image
}

// The bound of issue 10: tiled equals untiled within RMSE 1/255 (GL float targets: in practice
// the tiles' float sums differ from the frame's only by rounding).
TEST(Tiles, TiledEqualsUntiled) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Renderer& r = test::renderer();
    r.setVolume(v);
    for (bool perspective : {false, true}) {
        const Scene s = tiledScene(*v, perspective);
        r.render(s, 200, 150);
        const Image whole = r.readImage();
        TileOptions o;
        o.maxTile = 150;
        int calls = 0;
        double last = 0;
        o.progress = [&](double f) {
            EXPECT_GE(f + 1e-12, last);
            last = f;
            ++calls;
            return true;
        };
        const TileLayout t = tileLayout(s, 200, 150, o.maxTile);
        ASSERT_GT(t.columns * t.rows, 2);
        const Image tiled = renderTiledImage(r, s, 200, 150, o);
        const ImageDifference d = compareImages(tiled, whole);
        std::printf("[metric] %s, %dx%d tiles of %d + %d margin: tiled vs untiled RMSE %.2e, max %.2e\n",
                    perspective ? "perspective" : "orthographic", t.columns, t.rows, t.core, t.margin, d.rmse, d.maxAbs);
        EXPECT_LE(d.rmse, 1.0 / 255.0);
        EXPECT_LE(d.maxAbs, 4.0 / 255.0);
        EXPECT_GT(calls, 0);
        EXPECT_DOUBLE_EQ(last, 1.0);
        writeImage(test::outputDir("tiles") + (perspective ? "/tiled_persp.png" : "/tiled.png"), tiled);
    }
}

// Without the margin a tile's halos would end at its border: the test above can fail.
TEST(Tiles, NoMarginShowsSeams) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Renderer& r = test::renderer();
    r.setVolume(v);
    const Scene s = tiledScene(*v, false);
    r.render(s, 200, 150);
    const Image whole = r.readImage();
    Image seams(200, 150);
    for (int y0 = 0; y0 < 150; y0 += 75)
        for (int x0 = 0; x0 < 200; x0 += 100) {
            RenderOptions ro;
            ro.window = {200, 150, x0, y0};
            r.render(s, 100, 75, ro);
            const Image t = r.readImage();
            for (int y = 0; y < 75; ++y) std::memcpy(seams.at(x0, y0 + y), t.at(0, y), sizeof(float) * 400);
        }
    EXPECT_GT(compareImages(seams, whole).maxAbs, 0.05);
}

TEST(Tiles, WriterWritesBandsTopDown) {
    Image img(7, 5);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) {
            float* p = img.at(x, y);
            p[0] = x / 7.0f; p[1] = y / 5.0f; p[2] = 0.5f; p[3] = 1.0f;
        }
    const std::string dir = test::outputDir("tiles");
    writeImage(dir + "/whole.png", img);
    {
        ImageWriter w(dir + "/bands.png", 7, 5);
        w.writeBand(crop(img, 0, 3, 7, 2));  // the top two rows first
        w.writeBand(crop(img, 0, 0, 7, 3));
        EXPECT_THROW(w.writeBand(crop(img, 0, 0, 7, 1)), InputError);  // no rows left
        w.finish();
    }
    EXPECT_EQ(compareImages(readImage(dir + "/bands.png"), readImage(dir + "/whole.png")).maxAbs, 0.0);
    {
        ImageWriter w(dir + "/unfinished.png", 7, 5);
        w.writeBand(crop(img, 0, 3, 7, 2));
    }  // destroyed unfinished (a cancel): nothing is left behind
    EXPECT_FALSE(std::filesystem::exists(dir + "/unfinished.png"));
    for (const auto& e : std::filesystem::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".~"), std::string::npos) << e.path();
}

// Layered figures (Layers.h): background, volume, one layer a halo; composited with "over" in
// order, the layers read back from the TIFF and the EXR give the flat figure within 1/255.
TEST(Layers, RecombineToTheFlatFigure) {
    auto v = std::make_shared<Volume>(makeDemoVolume(48));
    Renderer& r = test::renderer();
    r.setVolume(v);
    Scene s = test::sceneFor(*v, 96, 80);
    applyPreset(s, builtinPreset("depth-and-contour"));
    s.halos.push_back(builtinPreset("cyan-glow").halos.front());
    s.haloSettings.referenceSize = 80;
    r.render(s, 96, 80);
    const Image flat = r.readImage();
    const std::vector<Layer> layers = renderLayers(r, s, 96, 80);
    ASSERT_EQ(layers.size(), 2 + s.halos.size());
    EXPECT_EQ(layers[0].name, "Background");
    EXPECT_EQ(layers[1].name, "Volume");
    const ImageDifference mem = compareImages(flattenLayers(layers), flat);
    std::printf("[metric] layers in memory vs flat: RMSE %.2e, max %.2e\n", mem.rmse, mem.maxAbs);
    EXPECT_LE(mem.maxAbs, 1e-5);
    // Each halo changes something, and a darkening halo's layer is dark.
    for (std::size_t k = 2; k < layers.size(); ++k) {
        double alpha = 0;
        for (std::size_t i = 3; i < layers[k].image.pixels.size(); i += 4) alpha += layers[k].image.pixels[i];
        EXPECT_GT(alpha, 1.0) << layers[k].name;
    }
    for (const char* ext : {".tif", ".exr"}) {
        const std::string path = test::outputDir("tiles") + "/layers" + ext;
        writeLayeredImage(path, layers, "{}");
        const std::vector<Layer> back = readLayeredImage(path);
        ASSERT_EQ(back.size(), layers.size()) << ext;
        for (std::size_t k = 0; k < back.size(); ++k) EXPECT_EQ(back[k].name, layers[k].name) << ext;
        const ImageDifference d = compareImages(flattenLayers(back), flat);
        std::printf("[metric] %s layers recombined vs flat: RMSE %.2e, max %.2e\n", ext, d.rmse, d.maxAbs);
        EXPECT_LE(d.rmse, 1.0 / 255.0) << ext;
        EXPECT_LE(d.maxAbs, 4.0 / 255.0) << ext;
    }
    EXPECT_THROW(writeLayeredImage(test::outputDir("tiles") + "/layers.png", layers), InputError);
}

// More halo groups take smaller tiles of about the same memory: a 4000-pixel figure is one tile
// with four halos, several with sixteen (groups 4: tiles of 4096 * sqrt(120 / 312) = 2540 px).
TEST(Tiles, MoreHaloGroupsTakeSmallerTiles) {
    Scene s;
    s.halos.assign(4, HaloParams{});
    EXPECT_FALSE(tileLayout(s, 4000, 4000, kDefaultMaxTile).tiled());
    s.halos.assign(16, HaloParams{});
    const TileLayout t = tileLayout(s, 4000, 4000, kDefaultMaxTile);
    EXPECT_TRUE(t.tiled());
    EXPECT_LE(t.core + 2 * t.margin, 2540);
    s.halos.resize(5);
    for (std::size_t j = 0; j < 4; ++j) s.halos[j].enabled = false;  // the last group in use counts
    EXPECT_TRUE(tileLayout(s, 4000, 4000, kDefaultMaxTile).tiled());
}
