// A small picture of a DICOM series' middle slice, for a series browser: the listing orders the
// series' files as the reader stacks them, the thumbnail decodes the middle one (through the
// reader's decode path: DCMTK, GDCM for JPEG 2000), windows it and scales it down.
#include "io/DicomPixels.h"
#include "io/DicomSlice.h"
#include "io/IoCommon.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace halo::io {

namespace {

/// For each output pixel along an axis of n inputs scaled to m outputs, the input pixels it
/// covers and their weights (the overlap of the footprints; the weights add up to 1).
struct Tap {
    int first = 0;
    std::vector<double> weights;
};

std::vector<Tap> boxTaps(int n, int m) {
    std::vector<Tap> taps(static_cast<std::size_t>(m));
    const double scale = double(n) / m;
    for (int o = 0; o < m; ++o) {
        const double a = o * scale, b = (o + 1) * scale;
        Tap& t = taps[std::size_t(o)];
        t.first = std::clamp(int(std::floor(a)), 0, n - 1);
        const int last = std::clamp(int(std::ceil(b)) - 1, t.first, n - 1);
        double sum = 0;
        for (int i = t.first; i <= last; ++i) {
            const double w = std::max(0.0, std::min(b, i + 1.0) - std::max(a, double(i)));
            t.weights.push_back(w);
            sum += w;
        }
        for (double& w : t.weights) w = sum > 0 ? w / sum : 1.0 / double(t.weights.size());
    }
    return taps;
}

/// Area-averages a w x h image of c interleaved channels to ow x oh.
std::vector<double> resample(const std::vector<double>& in, int w, int h, int c, int ow, int oh) {
    const auto tx = boxTaps(w, ow), ty = boxTaps(h, oh);
    std::vector<double> rows(std::size_t(ow) * std::size_t(h) * std::size_t(c), 0.0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < ow; ++x)
            for (std::size_t k = 0; k < tx[std::size_t(x)].weights.size(); ++k) {
                const std::size_t from = (std::size_t(y) * std::size_t(w) + std::size_t(tx[std::size_t(x)].first) + k) * std::size_t(c);
                const std::size_t to = (std::size_t(y) * std::size_t(ow) + std::size_t(x)) * std::size_t(c);
                for (int ch = 0; ch < c; ++ch) rows[to + std::size_t(ch)] += tx[std::size_t(x)].weights[k] * in[from + std::size_t(ch)];
            }
    std::vector<double> out(std::size_t(ow) * std::size_t(oh) * std::size_t(c), 0.0);
    for (int y = 0; y < oh; ++y)
        for (std::size_t k = 0; k < ty[std::size_t(y)].weights.size(); ++k) {
            const std::size_t from = (std::size_t(ty[std::size_t(y)].first) + k) * std::size_t(ow) * std::size_t(c);
            const std::size_t to = std::size_t(y) * std::size_t(ow) * std::size_t(c);
            for (std::size_t i = 0; i < std::size_t(ow) * std::size_t(c); ++i)
                out[to + i] += ty[std::size_t(y)].weights[k] * rows[from + i];
        }
    return out;
}

/// The value at fraction q (0..1) of the sorted values.
double percentile(std::vector<double> v, double q) {
    const auto at = v.begin() + std::ptrdiff_t(std::clamp(q, 0.0, 1.0) * double(v.size() - 1) + 0.5);
    std::nth_element(v.begin(), at, v.end());
    return *at;
}

/// One grey frame's stored words (masked, sign-extended) times the slope plus the intercept.
std::vector<double> greyValues(const std::uint8_t* frame, std::size_t pixels, const DicomSlice& s) {
    const std::size_t bytes = std::size_t(s.bitsAllocated / 8);
    std::vector<std::uint8_t> buf(frame, frame + pixels * bytes);
    const bool sign = s.pixelRep == 1;
    switch (s.bitsAllocated) {
    case 8: maskBits<std::int8_t>(buf.data(), pixels, s.bitsStored, s.highBit, sign); break;
    case 16: maskBits<std::int16_t>(buf.data(), pixels, s.bitsStored, s.highBit, sign); break;
    default: maskBits<std::int32_t>(buf.data(), pixels, s.bitsStored, s.highBit, sign); break;
    }
    std::vector<double> v(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t* p = buf.data() + i * bytes;
        double x;
        if (bytes == 1) {
            x = sign ? double(std::int8_t(*p)) : double(*p);
        } else if (bytes == 2) {
            std::uint16_t u;
            std::memcpy(&u, p, 2);
            x = sign ? double(std::int16_t(u)) : double(u);
        } else {
            std::uint32_t u;
            std::memcpy(&u, p, 4);
            x = sign ? double(std::int32_t(u)) : double(u);
        }
        v[i] = x * s.slope + s.inter;
    }
    return v;
}

/// Thumbnail size: the slice's extent in mm, fit into maxSize x maxSize, no finer than the
/// slice's finer pixel spacing (never enlarged).
glm::ivec2 thumbnailSize(const DicomSlice& s, int maxSize) {
    auto ok = [](double d) { return std::isfinite(d) && d > 0; };
    const double sx = s.hasSpacing && ok(s.pixelSpacing[1]) ? s.pixelSpacing[1] : 1.0;
    const double sy = s.hasSpacing && ok(s.pixelSpacing[0]) ? s.pixelSpacing[0] : 1.0;
    const double w = s.cols * sx, h = s.rows * sy;
    const double scale = std::min(double(maxSize) / std::max(w, h), 1.0 / std::min(sx, sy));
    return {std::clamp(int(std::lround(w * scale)), 1, maxSize), std::clamp(int(std::lround(h * scale)), 1, maxSize)};
}

void checkFormat(const DicomSlice& s) {
    if (s.rows <= 0 || s.cols <= 0 || s.rows > 65535 || s.cols > 65535) fail(s.path, "no image size");
    if (s.bitsAllocated != 8 && s.bitsAllocated != 16 && s.bitsAllocated != 32)
        fail(s.path, "BitsAllocated " + std::to_string(s.bitsAllocated) + " is not supported");
    if (s.bitsStored < 1 || s.bitsStored > s.bitsAllocated || s.highBit < s.bitsStored - 1 || s.highBit >= s.bitsAllocated)
        fail(s.path, "BitsStored " + std::to_string(s.bitsStored) + " / HighBit " + std::to_string(s.highBit) +
                         " do not fit BitsAllocated " + std::to_string(s.bitsAllocated));
    if (s.spp != 1 && !(s.spp == 3 && isSupportedColorPhotometric(s.photometric) && s.bitsAllocated != 32))
        fail(s.path, "colour DICOM images of SamplesPerPixel " + std::to_string(s.spp) + ", " + s.photometric + ", " +
                         std::to_string(s.bitsAllocated) + " bits are not supported");
    if (s.frames < 1 || s.frames > 100000) fail(s.path, "NumberOfFrames " + std::to_string(s.frames) + " is invalid");
}

} // namespace

std::vector<std::string> stackedDicomFiles(std::vector<DicomSlice> slices) {
    VolumeInfo ignored;
    keepMainStack(slices, ignored);
    const bool positions = std::all_of(slices.begin(), slices.end(), [](const DicomSlice& s) { return s.hasPos && s.hasOri; });
    glm::dvec3 normal(0);
    if (positions && !slices.empty()) {
        const double* o = slices.front().ori;
        normal = glm::cross(glm::dvec3(o[0], o[1], o[2]), glm::dvec3(o[3], o[4], o[5]));
    }
    if (slices.size() > 1 && glm::length(normal) > 1e-6) {  // as plan() in DicomReader.cpp sorts
        normal = glm::normalize(normal);
        for (DicomSlice& s : slices) s.key = glm::dot(s.pos, normal);
        std::stable_sort(slices.begin(), slices.end(), [](const DicomSlice& x, const DicomSlice& y) { return x.key < y.key; });
    } else {
        std::stable_sort(slices.begin(), slices.end(), [](const DicomSlice& x, const DicomSlice& y) { return x.instance < y.instance; });
    }
    std::vector<std::string> files;
    for (const DicomSlice& s : slices) files.push_back(s.path);
    return files;
}

} // namespace halo::io

namespace halo {

SeriesThumbnail dicomSeriesThumbnail(const DicomSeriesInfo& series, int maxSize) {
    using namespace io;
    maxSize = std::clamp(maxSize, 1, 4096);
    if (series.files.empty())
        fail(series.folder.empty() ? "DICOM series '" + series.uid + "'" : series.folder, "the series lists no files");
    const std::string& file = series.files[series.files.size() / 2];
    regularFileSize(file, file);  // gone since the listing?
    std::string error;
    const auto slice = readDicomSlice(file, &error);
    if (!slice) fail(file, error);
    const DicomSlice& s = *slice;
    checkFormat(s);
    SeriesThumbnail t;
    t.file = file;
    t.frame = s.frames / 2;
    t.color = s.spp == 3;
    const DicomPixelData pd = decodeDicomPixels(s);
    const std::size_t pixels = std::size_t(s.rows) * std::size_t(s.cols);
    const std::size_t frameBytes = pixels * std::size_t(s.bitsAllocated / 8) * std::size_t(s.spp);
    const std::uint8_t* frame = pd.bytes + frameBytes * std::size_t(t.frame);
    const glm::ivec2 size = thumbnailSize(s, maxSize);
    t.width = size.x;
    t.height = size.y;
    t.rgb.resize(std::size_t(t.width) * std::size_t(t.height) * 3);
    if (t.color) {
        if (pd.photometric != "RGB" && pd.photometric != "YBR_FULL")
            fail(file, "colour pixel data in " + pd.photometric + " after decoding (RGB or YBR_FULL expected)");
        std::vector<std::uint8_t> rgb;
        colorFrameToRgb(frame, pixels, s.bitsAllocated, s.bitsStored, pd.planar == 1, pd.photometric, rgb);
        const auto small = resample(std::vector<double>(rgb.begin(), rgb.end()), s.cols, s.rows, 3, t.width, t.height);
        for (std::size_t i = 0; i < small.size(); ++i) t.rgb[i] = std::uint8_t(std::lround(std::clamp(small[i], 0.0, 255.0)));
        return t;
    }
    const std::vector<double> values = greyValues(frame, pixels, s);
    const double lo = percentile(values, 0.01), hi = percentile(values, 0.99);
    const bool invert = pd.photometric == "MONOCHROME1";  // low values bright
    const auto small = resample(values, s.cols, s.rows, 1, t.width, t.height);
    for (std::size_t i = 0; i < small.size(); ++i) {
        // A window of no width (a flat slice, or one value in 98% of the pixels) thresholds.
        double g = hi > lo ? (small[i] - lo) / (hi - lo) : (small[i] > lo ? 1.0 : 0.0);
        g = std::clamp(g, 0.0, 1.0);
        if (invert) g = 1.0 - g;
        const auto b = std::uint8_t(std::lround(g * 255.0));
        t.rgb[3 * i] = t.rgb[3 * i + 1] = t.rgb[3 * i + 2] = b;
    }
    return t;
}

SeriesThumbnail dicomSeriesThumbnail(const std::string& path, const std::string& seriesUid, int maxSize) {
    for (const DicomSeriesInfo& s : listDicomSeries(path))
        if (s.uid == seriesUid) return dicomSeriesThumbnail(s, maxSize);
    io::fail(path, "no series with SeriesInstanceUID " + seriesUid);
}

} // namespace halo
