// Series thumbnails for the studio's series browser: the middle slice of the series as the
// reader stacks it (by position, else InstanceNumber), windowed, scaled to fit keeping its shape
// in mm; compressed files give the same picture; what cannot be read is named.
#include "TestFiles.h"

#include "halo/Error.h"
#include "halo/VolumeIO.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

using namespace halo;
using namespace halo::test;

namespace {

int grey(const SeriesThumbnail& t, int x, int y) { return t.rgb[3 * (std::size_t(y) * std::size_t(t.width) + std::size_t(x))]; }

// Series A (CT, 5 slices of 40 x 30 pixels of 0.5 x 1 mm, 2 mm apart): the slice at position k
// has a bright band in columns 8k..8k+7. Neither file names nor InstanceNumbers follow the positions.
// Series B (MR, 3 slices of 16 x 16, no positions): the slice of InstanceNumber n has a bright
// band in rows 5(n-1)..5(n-1)+4; file names run against the InstanceNumbers.
void writeTwoSeries(const std::string& dir) {
    const int order[5] = {3, 0, 4, 1, 2};  // file i holds position order[i]
    for (int i = 0; i < 5; ++i) {
        const int k = order[i];
        DicomSliceSpec s;
        s.seriesUid = "1.2.3.500";
        s.description = "band series";
        s.rows = 30;
        s.cols = 40;
        s.pixelSpacing = {1.0, 0.5};
        s.position = {0, 0, 2.0 * k};
        s.instance = (3 * k) % 5 + 1;  // sorted by these, the middle would be position 4
        std::vector<std::uint16_t> px(std::size_t(s.rows) * s.cols);
        for (int y = 0; y < s.rows; ++y)
            for (int x = 0; x < s.cols; ++x) px[std::size_t(y) * s.cols + x] = std::uint16_t(x / 8 == k ? 3000 : 100 + y);
        writeDicomSlice(dir + "/a" + std::to_string(i) + ".dcm", s, px);
    }
    for (int n = 1; n <= 3; ++n) {
        DicomSliceSpec s;
        s.seriesUid = "1.2.3.600";
        s.modality = "MR";
        s.seriesNumber = 2;
        s.rows = s.cols = 16;
        s.pixelSpacing = {0.75, 0.75};
        s.writePosition = false;
        s.instance = n;
        std::vector<std::uint16_t> px(256);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) px[std::size_t(y) * 16 + x] = std::uint16_t(y / 5 == n - 1 ? 900 : 20 + x);
        writeDicomSlice(dir + "/b" + std::to_string(4 - n) + ".dcm", s, px);
    }
}

std::string thumbnailError(const DicomSeriesInfo& s) {
    try {
        dicomSeriesThumbnail(s, 32);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(Thumbnail, MiddleSliceOfEachSeriesWindowedAndScaled) {
    TempDir t("thumb");
    const std::string dir = t.sub("two");
    writeTwoSeries(dir);
    const auto series = listDicomSeries(dir);
    ASSERT_EQ(series.size(), 2u);
    // The listing stacks the files as the reader does: by position, not name or InstanceNumber.
    ASSERT_EQ(series[0].files.size(), 5u);
    const char* byPosition[5] = {"a1.dcm", "a3.dcm", "a4.dcm", "a0.dcm", "a2.dcm"};
    for (int k = 0; k < 5; ++k) EXPECT_EQ(fs::path(series[0].files[std::size_t(k)]).filename(), byPosition[k]) << k;

    // A: 20 x 30 mm into 16 x 16 -> 11 x 16; the middle slice (position 2) has its band in the
    // middle fifth of the columns; the band is white, the background dark (1st..99th percentile).
    const SeriesThumbnail a = dicomSeriesThumbnail(series[0], 16);
    EXPECT_EQ(fs::path(a.file).filename(), "a4.dcm");
    EXPECT_EQ(a.width, 11);
    EXPECT_EQ(a.height, 16);
    ASSERT_EQ(a.rgb.size(), std::size_t(11 * 16 * 3));
    EXPECT_FALSE(a.color);
    for (int y = 0; y < a.height; ++y) {
        EXPECT_EQ(grey(a, 5, y), 255) << "band, row " << y;
        EXPECT_LT(grey(a, 1, y), 30) << "left of the band, row " << y;
        EXPECT_LT(grey(a, 9, y), 30) << "right of the band, row " << y;
        EXPECT_EQ(a.rgb[3 * std::size_t(y * a.width + 5) + 1], a.rgb[3 * std::size_t(y * a.width + 5)]);
    }
    // The background's gradient down the rows survives the window.
    EXPECT_LT(grey(a, 1, 1), grey(a, 1, 14));
    // The same through the folder and the UID.
    const SeriesThumbnail a2 = dicomSeriesThumbnail(dir, "1.2.3.500", 16);
    EXPECT_EQ(a2.rgb, a.rgb);

    // B: no positions, so by InstanceNumber: the middle is instance 2 (file b2), its band in rows
    // 5..9. 12 x 12 mm of 0.75 mm pixels is never enlarged: 16 x 16 even for 96.
    const SeriesThumbnail b = dicomSeriesThumbnail(series[1], 96);
    EXPECT_EQ(fs::path(b.file).filename(), "b2.dcm");
    ASSERT_EQ(b.width, 16);
    ASSERT_EQ(b.height, 16);
    for (int x = 0; x < 16; ++x) {
        EXPECT_EQ(grey(b, x, 7), 255) << x;
        EXPECT_LT(grey(b, x, 2), 120) << x;
        EXPECT_LT(grey(b, x, 12), 120) << x;
    }

    // MONOCHROME1 (low values bright): the band turns black.
    {
        DcmFileFormat ff;
        ASSERT_TRUE(ff.loadFile(b.file.c_str()).good());
        ff.getDataset()->putAndInsertString(DCM_PhotometricInterpretation, "MONOCHROME1");
        ASSERT_TRUE(ff.saveFile(b.file.c_str(), EXS_LittleEndianExplicit).good());
    }
    const SeriesThumbnail inv = dicomSeriesThumbnail(series[1], 96);
    for (int x = 0; x < 16; ++x) EXPECT_EQ(grey(inv, x, 7), 0) << x;
    EXPECT_GT(grey(inv, 0, 2), 135);
}

TEST(Thumbnail, CompressedSeriesGivesTheSamePicture) {
#ifndef HALO_GDCMCONV
    GTEST_SKIP() << "gdcmconv not found (Debian package libgdcm-tools, in .ci/packages-io.txt)";
#else
    TempDir t("thumbj2k");
    const std::string dir = t.sub("plain");
    writeTwoSeries(dir);
    const SeriesThumbnail ref = dicomSeriesThumbnail(dir, "1.2.3.500", 24);
    for (const std::string mode : {"--j2k", "--jpegls", "--rle"}) {
        const std::string out = t.sub(mode.substr(2));
        for (const auto& e : fs::directory_iterator(dir)) {
            const std::string cmd = std::string(HALO_GDCMCONV) + " " + mode + " '" + e.path().string() + "' '" + out + "/" +
                                    e.path().filename().string() + "'";
            ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        }
        const SeriesThumbnail c = dicomSeriesThumbnail(out, "1.2.3.500", 24);
        EXPECT_EQ(fs::path(c.file).filename(), "a4.dcm") << mode;
        EXPECT_EQ(c.width, ref.width) << mode;
        EXPECT_EQ(c.height, ref.height) << mode;
        EXPECT_EQ(c.rgb, ref.rgb) << mode;
    }
#endif
}

TEST(Thumbnail, UnreadableFilesAreNamed) {
    TempDir t("thumbbad");
    const std::string dir = t.sub("two");
    writeTwoSeries(dir);
    auto series = listDicomSeries(dir);
    ASSERT_EQ(series.size(), 2u);
    // The middle file gone since the listing.
    fs::remove(series[0].files[2]);
    std::string m = thumbnailError(series[0]);
    EXPECT_NE(m.find(series[0].files[2]), std::string::npos) << m;
    // A file whose pixel data are short of its Rows x Columns.
    const std::string shortDir = t.sub("short");
    DicomSliceSpec s;
    s.rows = s.cols = 16;
    writeDicomSlice(shortDir + "/cut.dcm", s, std::vector<std::uint16_t>(100, 7));
    const auto cut = listDicomSeries(shortDir);
    ASSERT_EQ(cut.size(), 1u);
    m = thumbnailError(cut[0]);
    EXPECT_NE(m.find("cut.dcm"), std::string::npos) << m;
    EXPECT_NE(m.find("pixel data"), std::string::npos) << m;
    // Not DICOM at all: the file's header cannot be read.
    writeFile(series[1].files[1], "not a DICOM file, but long enough to be taken for one by its name");
    m = thumbnailError(series[1]);
    EXPECT_NE(m.find(series[1].files[1]), std::string::npos) << m;
    // No such series, no such folder.
    try {
        dicomSeriesThumbnail(dir, "9.9.9", 32);
        ADD_FAILURE() << "a thumbnail of a series that is not there";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("9.9.9"), std::string::npos) << e.what();
    }
    EXPECT_THROW(dicomSeriesThumbnail(t.file("absent"), "1.2.3.500", 32), InputError);
    EXPECT_THROW(dicomSeriesThumbnail(DicomSeriesInfo{}, 32), InputError);
}

// The shared MR series (35 sagittal slices of 256 x 256): the thumbnail is its middle slice,
// k = 17 of the loaded volume, 96 x 96.
TEST(Thumbnail, SharedMrSeriesShowsItsMiddleSlice) {
    const std::string path = std::string(HALO_SHARED_DATA) + "/dicom_series_mr";
    if (!fs::exists(path)) GTEST_SKIP() << "shared data not found: " << path << " (../shared/data is absent on this machine)";
    const auto series = listDicomSeries(path);
    ASSERT_EQ(series.size(), 1u);
    ASSERT_EQ(series[0].files.size(), 35u);
    const SeriesThumbnail t = dicomSeriesThumbnail(series[0], 96);
    EXPECT_EQ(t.file, series[0].files[17]);
    ASSERT_EQ(t.width, 96);
    ASSERT_EQ(t.height, 96);
    EXPECT_FALSE(t.color);
    const Volume v = loadVolume(path);
    // Correlation of the thumbnail with each slice of the volume, sampled at the thumbnail's
    // pixel centres: the best is the middle slice.
    auto correlation = [&](int k) {
        double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
        const double n = double(t.width) * t.height;
        for (int y = 0; y < t.height; ++y)
            for (int x = 0; x < t.width; ++x) {
                const double a = grey(t, x, y);
                const double b = v.value(int((x + 0.5) * v.dims().x / t.width), int((y + 0.5) * v.dims().y / t.height), k);
                sx += a, sy += b, sxx += a * a, syy += b * b, sxy += a * b;
            }
        return (sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
    };
    int best = -1;
    double bestR = -2;
    for (int k = 0; k < v.dims().z; ++k)
        if (const double r = correlation(k); r > bestR) bestR = r, best = k;
    EXPECT_EQ(best, 17);
    EXPECT_GT(bestR, 0.9);
    // Windowed: dark background, bright tissue.
    int dark = 0, bright = 0;
    for (std::size_t i = 0; i < t.rgb.size(); i += 3) dark += t.rgb[i] < 20, bright += t.rgb[i] > 200;
    EXPECT_GT(dark, 96 * 96 / 10);
    EXPECT_GT(bright, 96);
}
