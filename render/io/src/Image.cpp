#include "halo/Image.h"

#include "halo/Error.h"

#include "ColorProfile.h"
#include "ImageFiles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <OpenImageIO/imageio.h>

namespace halo {

namespace detail {
std::string lowerExtension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e;
}

std::filesystem::path temporaryImagePath(const std::string& path) {
    const std::filesystem::path target(path);
    return target.parent_path() / (".~" + target.filename().string() + ".tmp" + target.extension().string());
}

void removeQuietly(const std::filesystem::path& p) {
    std::error_code ec;
    std::filesystem::remove(p, ec);
}

void moveIntoPlace(const std::filesystem::path& tmp, const std::string& path) {
    std::error_code ec;
    std::filesystem::rename(tmp, std::filesystem::path(path), ec);
    if (ec) {
        removeQuietly(tmp);
        throw InputError(path + ": cannot move the written image into place: " + ec.message());
    }
}
} // namespace detail

using detail::lowerExtension;

bool isSupportedImageExtension(const std::string& path) {
    const std::string e = lowerExtension(path);
    return e == ".png" || e == ".tif" || e == ".tiff" || e == ".exr" || e == ".jpg" || e == ".jpeg";
}

struct ImageWriter::Impl {
    std::string path;
    std::filesystem::path tmp;
    std::unique_ptr<OIIO::ImageOutput> out;
    std::unique_ptr<detail::CmykSeparation> separation;  // with a CMYK profile: written by `cmyk`
    std::unique_ptr<detail::CmykTiffWriter> cmyk;
    int width = 0, height = 0, channels = 3, next = 0;  // next: the next file row (top-down)
    bool alpha = false, exr = false, done = false;

    [[noreturn]] void fail(const std::string& what) {
        const std::string err = out ? out->geterror() : std::string();
        out.reset();
        cmyk.reset();
        detail::removeQuietly(tmp);
        done = true;
        throw InputError(path + ": " + what + (err.empty() ? "" : ": " + err));
    }
};

namespace {

// The print resolution and the colour profile, as OpenImageIO's writers take them.
void printAttributes(OIIO::ImageSpec& spec, const std::string& ext, const ImageWriteOptions& opt) {
    if (opt.dpi > 0) {
        if (ext == ".png") {
            // pHYs holds whole pixels per metre; OpenImageIO truncates what it converts from
            // inches, so it gets metres, rounded (300 dpi: 11811.02 -> 11811).
            spec.attribute("XResolution", float(std::lround(opt.dpi / 0.0254)));
            spec.attribute("YResolution", float(std::lround(opt.dpi / 0.0254)));
            spec.attribute("ResolutionUnit", "m");
        } else {
            spec.attribute("XResolution", float(opt.dpi));
            spec.attribute("YResolution", float(opt.dpi));
            // OpenImageIO's JPEG writer takes "in" for JFIF's dots per inch (it reads "inch" as none).
            spec.attribute("ResolutionUnit", ext == ".jpg" || ext == ".jpeg" ? "in" : "inch");
        }
        if (ext == ".exr") spec.attribute("HaloStudio:DPI", float(opt.dpi));
    }
    if (opt.srgbProfile && ext != ".exr") {
        const std::vector<unsigned char>& icc = detail::srgbIccProfile();
        spec.attribute("ICCProfile", OIIO::TypeDesc(OIIO::TypeDesc::UINT8, int(icc.size())), icc.data());
    }
}

} // namespace

ImageWriter::ImageWriter(const std::string& path, int width, int height, const ImageWriteOptions& opt)
    : d_(std::make_unique<Impl>()) {
    Impl& d = *d_;
    d.path = path;
    const std::string e = lowerExtension(path);
    if (!isSupportedImageExtension(path))
        throw InputError(path + ": unknown image type '" + e + "' (use .png, .tif, .exr or .jpg)");
    if (width < 1 || height < 1) throw InputError(path + ": empty image");
    const bool jpeg = e == ".jpg" || e == ".jpeg";
    const bool tiff = e == ".tif" || e == ".tiff";
    if (!opt.cmykProfile.empty() && !tiff)
        throw InputError(path + ": a CMYK figure (profile " + opt.cmykProfile + ") is written to a .tif only, not '" + e + "'");
    d.exr = e == ".exr";
    d.alpha = opt.alpha && !jpeg && opt.cmykProfile.empty();
    d.channels = d.alpha ? 4 : 3;
    d.width = width;
    d.height = height;
    OIIO::TypeDesc format = OIIO::TypeDesc::UINT8;
    if (d.exr) format = OIIO::TypeDesc::HALF;
    else if (!jpeg && opt.bits == 16) format = OIIO::TypeDesc::UINT16;
    else if (!jpeg && opt.bits != 8) throw InputError(path + ": bits must be 8 or 16");
    d.tmp = detail::temporaryImagePath(path);
    if (!opt.cmykProfile.empty()) {
        d.separation = std::make_unique<detail::CmykSeparation>(opt.cmykProfile);
        d.cmyk = std::make_unique<detail::CmykTiffWriter>(path, d.tmp.string(), width, height, opt.bits, opt.dpi,
                                                          *d.separation, opt.sceneJson);
        return;
    }
    d.out = OIIO::ImageOutput::create(path);
    if (!d.out) throw InputError(path + ": cannot create an image writer: " + OIIO::geterror());
    OIIO::ImageSpec spec(width, height, d.channels, format);
    if (d.alpha) spec.alpha_channel = 3;
    if (!opt.sceneJson.empty()) spec.attribute("HaloStudio:Scene", opt.sceneJson);
    spec.attribute("Software", "Halo Studio");
    if (jpeg) spec.attribute("CompressionQuality", 95);
    printAttributes(spec, e, opt);
    if (!d.out->open(d.tmp.string(), spec)) d.fail("cannot write image");
}

ImageWriter::~ImageWriter() {
    if (d_ && !d_->done) {  // not finished: nothing half-written stays behind
        d_->out.reset();
        d_->cmyk.reset();
        detail::removeQuietly(d_->tmp);
    }
}

int ImageWriter::rowsLeft() const { return d_->height - d_->next; }

void ImageWriter::writeBand(const Image& band) {
    Impl& d = *d_;
    if (d.done) throw InputError(d.path + ": the image is already finished");
    if (band.width != d.width || band.height < 1 || band.height > rowsLeft())
        throw InputError(d.path + ": a band of " + std::to_string(band.width) + "x" + std::to_string(band.height) +
                         " does not fit the " + std::to_string(rowsLeft()) + " rows left of width " + std::to_string(d.width));
    // Top-down rows; straight alpha for PNG/TIFF/JPEG, premultiplied for EXR (its convention).
    // Converted and written 256 rows at a time, so a band costs no second copy of itself.
    const int channels = d.channels;
    constexpr int kRows = 256;
    std::vector<float> buf(std::size_t(band.width) * std::min(kRows, band.height) * channels);
    for (int y0 = 0; y0 < band.height; y0 += kRows) {
        const int rows = std::min(kRows, band.height - y0);
        for (int y = 0; y < rows; ++y)
            for (int x = 0; x < band.width; ++x) {
                const float* p = band.at(x, band.height - 1 - (y0 + y));
                float r = p[0], g = p[1], b = p[2], a = std::clamp(p[3], 0.0f, 1.0f);
                if (!d.alpha) {  // over white where something is still transparent
                    r += 1.0f - a; g += 1.0f - a; b += 1.0f - a;
                } else if (!d.exr && a > 0) {
                    r /= a; g /= a; b /= a;
                }
                float* o = &buf[(std::size_t(y) * band.width + x) * channels];
                o[0] = std::clamp(r, 0.0f, 1.0f); o[1] = std::clamp(g, 0.0f, 1.0f); o[2] = std::clamp(b, 0.0f, 1.0f);
                if (d.alpha) o[3] = a;
            }
        if (d.cmyk) {
            try { d.cmyk->writeRows(d.next + y0, rows, buf.data()); } catch (const InputError& e) { d.fail(e.what()); }
        } else if (!d.out->write_scanlines(d.next + y0, d.next + y0 + rows, 0, OIIO::TypeDesc::FLOAT, buf.data())) {
            d.fail("cannot write image");
        }
    }
    d.next += band.height;
}

void ImageWriter::finish() {
    Impl& d = *d_;
    if (d.done) return;
    if (rowsLeft() != 0) d.fail(std::to_string(rowsLeft()) + " rows were never written");
    if (d.cmyk) {
        try { d.cmyk->close(); } catch (const InputError& e) { d.fail(e.what()); }
        d.cmyk.reset();
    } else if (!d.out->close()) {
        d.fail("cannot write image");
    }
    d.out.reset();
    d.done = true;
    detail::moveIntoPlace(d.tmp, d.path);
}

void writeImage(const std::string& path, const Image& img, const ImageWriteOptions& opt) {
    ImageWriter w(path, img.width, img.height, opt);
    w.writeBand(img);
    w.finish();
}

Image readImage(const std::string& path, std::string* sceneJson) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw InputError(path + ": cannot open image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    const int c = spec.nchannels;
    if (c < 1 || spec.width < 1 || spec.height < 1 || spec.depth > 1)
        throw InputError(path + ": not a 2D image");
    std::vector<float> buf(std::size_t(spec.width) * spec.height * c);
    if (!in->read_image(0, 0, 0, c, OIIO::TypeDesc::FLOAT, buf.data()))
        throw InputError(path + ": cannot read image: " + in->geterror());
    if (sceneJson) *sceneJson = spec.get_string_attribute("HaloStudio:Scene");
    const bool exr = lowerExtension(path) == ".exr";
    Image img(spec.width, spec.height);
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x) {
            const float* p = &buf[(std::size_t(y) * spec.width + x) * c];
            float r = p[0], g = c >= 3 ? p[1] : p[0], b = c >= 3 ? p[2] : p[0];
            float a = c == 4 ? p[3] : (c == 2 ? p[1] : 1.0f);
            if (!exr) { r *= a; g *= a; b *= a; }
            float* o = img.at(x, spec.height - 1 - y);
            o[0] = r; o[1] = g; o[2] = b; o[3] = a;
        }
    return img;
}

ImageDifference compareImages(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw RenderError("image sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                          " vs " + std::to_string(b.width) + "x" + std::to_string(b.height));
    ImageDifference d;
    double sum = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int k = 0; k < 4; ++k) {
                const double e = double(a.at(x, y)[k]) - double(b.at(x, y)[k]);
                sum += e * e;
                if (!(std::fabs(e) <= d.maxAbs)) { d.maxAbs = std::fabs(e); d.maxX = x; d.maxY = y; }
            }
    d.rmse = std::sqrt(sum / (4.0 * a.width * a.height));
    // SSIM (Wang et al. 2004) on luminance with the usual constants for a [0,1] range.
    auto lum = [](const Image& im, int x, int y) {
        const float* p = im.at(x, y);
        return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] + (1.0 - p[3]);  // over white
    };
    const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    const int w = 8;
    double ssimSum = 0;
    int windows = 0;
    for (int y0 = 0; y0 + w <= a.height; y0 += 4)
        for (int x0 = 0; x0 + w <= a.width; x0 += 4) {
            double ma = 0, mb = 0, va = 0, vb = 0, cov = 0;
            for (int y = y0; y < y0 + w; ++y)
                for (int x = x0; x < x0 + w; ++x) { ma += lum(a, x, y); mb += lum(b, x, y); }
            ma /= w * w; mb /= w * w;
            for (int y = y0; y < y0 + w; ++y)
                for (int x = x0; x < x0 + w; ++x) {
                    const double da = lum(a, x, y) - ma, db = lum(b, x, y) - mb;
                    va += da * da; vb += db * db; cov += da * db;
                }
            va /= w * w - 1; vb /= w * w - 1; cov /= w * w - 1;
            ssimSum += ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
            ++windows;
        }
    d.ssim = windows ? ssimSum / windows : 1.0;
    d.stripe = stripeMeasure(a, b);
    return d;
}

double stripeMeasure(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height) throw RenderError("image sizes differ");
    const int w = a.width, h = a.height;
    if (w == 0 || h == 0) return 0;
    // Luminance over white, its 5x5 box blur (edges clamped), and the high-pass image - blur.
    auto highPass = [&](const Image& im) {
        std::vector<double> l(std::size_t(w) * h), out(l.size());
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float* p = im.at(x, y);
                l[std::size_t(y) * w + x] = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] + (1.0 - p[3]);
            }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double sum = 0;
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx)
                        sum += l[std::size_t(std::clamp(y + dy, 0, h - 1)) * w + std::clamp(x + dx, 0, w - 1)];
                out[std::size_t(y) * w + x] = l[std::size_t(y) * w + x] - sum / 25.0;
            }
        return out;
    };
    const std::vector<double> ha = highPass(a), hb = highPass(b);
    std::vector<double> diff(ha.size());
    for (std::size_t i = 0; i < ha.size(); ++i) diff[i] = std::fabs(ha[i] - hb[i]);
    const std::size_t k = std::min(diff.size() - 1, std::size_t(std::floor(0.995 * double(diff.size()))));
    std::nth_element(diff.begin(), diff.begin() + std::ptrdiff_t(k), diff.end());
    return diff[k] * 255.0;
}

Image differenceImage(const Image& a, const Image& b, float gain) {
    Image d(a.width, a.height);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            for (int k = 0; k < 3; ++k)
                d.at(x, y)[k] = std::min(1.0f, std::fabs(a.at(x, y)[k] - b.at(x, y)[k]) * gain);
            d.at(x, y)[3] = 1.0f;
        }
    return d;
}

Image overBackground(const Image& img, glm::dvec3 rgb) {
    Image o = img;
    for (std::size_t i = 0; i < o.pixels.size(); i += 4) {
        const float a = o.pixels[i + 3];
        for (int k = 0; k < 3; ++k) o.pixels[i + k] += float((1.0 - a) * rgb[k]);
        o.pixels[i + 3] = 1.0f;
    }
    return o;
}

} // namespace halo
