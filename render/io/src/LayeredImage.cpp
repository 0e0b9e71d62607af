#include "halo/LayeredImage.h"

#include "halo/Error.h"

#include "ColorProfile.h"
#include "ImageFiles.h"

#include <algorithm>
#include <filesystem>
#include <memory>

#include <OpenImageIO/imageio.h>
#include <tiffio.h>

namespace halo {

using detail::lowerExtension;
using detail::moveIntoPlace;
using detail::removeQuietly;
using detail::temporaryImagePath;

namespace {

// Top-down rows for a file, from a bottom-up image.
std::vector<float> topDown(const Image& img) {
    std::vector<float> buf(img.pixels.size());
    const std::size_t row = std::size_t(img.width) * 4;
    for (int y = 0; y < img.height; ++y)
        std::copy_n(img.at(0, img.height - 1 - y), row, &buf[std::size_t(y) * row]);
    return buf;
}

// One page a layer, 16-bit RGBA with associated (premultiplied) alpha, the layer's name in the
// PageName tag (GIMP names the layers after it), the resolution and the sRGB profile on every
// page (a paint program may take either from any layer). Through libtiff: OpenImageIO 2.4
// writes no PageName.
void writeLayeredTiff(const std::string& path, const std::filesystem::path& tmp, const std::vector<Layer>& layers,
                      const std::string& sceneJson, double dpi) {
    const std::vector<unsigned char>& icc = detail::srgbIccProfile();
    TIFF* t = TIFFOpen(tmp.string().c_str(), "w");
    if (!t) throw InputError(path + ": cannot write image (cannot create " + tmp.string() + ")");
    auto fail = [&](const std::string& what) {
        TIFFClose(t);
        removeQuietly(tmp);
        throw InputError(path + ": " + what);
    };
    const uint16_t extra[1] = {EXTRASAMPLE_ASSOCALPHA};
    for (std::size_t k = 0; k < layers.size(); ++k) {
        const Image& img = layers[k].image;
        TIFFSetField(t, TIFFTAG_IMAGEWIDTH, uint32_t(img.width));
        TIFFSetField(t, TIFFTAG_IMAGELENGTH, uint32_t(img.height));
        TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, uint16_t(16));
        TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, uint16_t(4));
        TIFFSetField(t, TIFFTAG_EXTRASAMPLES, uint16_t(1), extra);
        TIFFSetField(t, TIFFTAG_PHOTOMETRIC, uint16_t(PHOTOMETRIC_RGB));
        TIFFSetField(t, TIFFTAG_PLANARCONFIG, uint16_t(PLANARCONFIG_CONTIG));
        TIFFSetField(t, TIFFTAG_COMPRESSION, uint16_t(COMPRESSION_ADOBE_DEFLATE));
        TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, uint32_t(16));
        TIFFSetField(t, TIFFTAG_SUBFILETYPE, uint32_t(FILETYPE_PAGE));
        TIFFSetField(t, TIFFTAG_PAGENUMBER, uint16_t(k), uint16_t(layers.size()));
        TIFFSetField(t, TIFFTAG_PAGENAME, layers[k].name.c_str());
        TIFFSetField(t, TIFFTAG_SOFTWARE, "Halo Studio");
        TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, k == 0 && !sceneJson.empty() ? sceneJson.c_str() : "blend: normal");
        TIFFSetField(t, TIFFTAG_ICCPROFILE, uint32_t(icc.size()), icc.data());
        if (dpi > 0) {
            TIFFSetField(t, TIFFTAG_XRESOLUTION, float(dpi));
            TIFFSetField(t, TIFFTAG_YRESOLUTION, float(dpi));
            TIFFSetField(t, TIFFTAG_RESOLUTIONUNIT, uint16_t(RESUNIT_INCH));
        }
        std::vector<uint16_t> row(std::size_t(img.width) * 4);
        for (int y = 0; y < img.height; ++y) {
            const float* p = img.at(0, img.height - 1 - y);
            for (std::size_t i = 0; i < row.size(); ++i)
                row[i] = uint16_t(std::lround(std::clamp(double(p[i]), 0.0, 1.0) * 65535.0));
            if (TIFFWriteScanline(t, row.data(), uint32_t(y), 0) < 0) fail("cannot write layer '" + layers[k].name + "'");
        }
        if (!TIFFWriteDirectory(t)) fail("cannot write layer '" + layers[k].name + "'");
    }
    TIFFClose(t);
}

// One named part a layer, half float, premultiplied (EXR's convention).
void writeLayeredExr(const std::string& path, const std::filesystem::path& tmp, const std::vector<Layer>& layers,
                     const std::string& sceneJson, double dpi) {
    std::vector<OIIO::ImageSpec> specs;
    for (const Layer& l : layers) {
        OIIO::ImageSpec spec(l.image.width, l.image.height, 4, OIIO::TypeDesc::HALF);
        spec.alpha_channel = 3;
        spec.attribute("oiio:subimagename", l.name);
        spec.attribute("HaloStudio:BlendMode", "normal");
        spec.attribute("Software", "Halo Studio");
        if (dpi > 0) {
            spec.attribute("XResolution", float(dpi));
            spec.attribute("YResolution", float(dpi));
            spec.attribute("ResolutionUnit", "inch");
            spec.attribute("HaloStudio:DPI", float(dpi));
        }
        if (!sceneJson.empty() && &l == &layers.front()) spec.attribute("HaloStudio:Scene", sceneJson);
        specs.push_back(spec);
    }
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw InputError(path + ": cannot create an image writer: " + OIIO::geterror());
    if (!out->supports("multiimage")) throw InputError(path + ": this format cannot hold several layers");
    auto fail = [&](const std::string& what) {
        const std::string err = out->geterror();
        out.reset();
        removeQuietly(tmp);
        throw InputError(path + ": " + what + (err.empty() ? "" : ": " + err));
    };
    if (!out->open(tmp.string(), int(specs.size()), specs.data())) fail("cannot write image");
    for (std::size_t i = 0; i < layers.size(); ++i) {
        if (i > 0 && !out->open(tmp.string(), specs[i], OIIO::ImageOutput::AppendSubimage)) fail("cannot add a layer");
        const std::vector<float> buf = topDown(layers[i].image);
        if (!out->write_image(OIIO::TypeDesc::FLOAT, buf.data())) fail("cannot write layer '" + layers[i].name + "'");
    }
    if (!out->close()) fail("cannot write image");
}

} // namespace

Image differenceLayer(const Image& below, const Image& above) {
    if (below.width != above.width || below.height != above.height)
        throw RenderError("layers of different sizes (" + std::to_string(below.width) + "x" + std::to_string(below.height) +
                          " and " + std::to_string(above.width) + "x" + std::to_string(above.height) + ")");
    Image out(below.width, below.height);
    for (std::size_t i = 0; i < below.pixels.size(); i += 4) {
        // The least opacity a with which some colour L over B gives A, channel by channel:
        // brightening needs a >= (A - B) / (1 - B), darkening a >= (B - A) / B.
        double a = 0;
        for (int c = 0; c < 3; ++c) {
            const double b = std::clamp(double(below.pixels[i + c]), 0.0, 1.0);
            const double t = std::clamp(double(above.pixels[i + c]), 0.0, 1.0);
            if (t > b) a = std::max(a, (t - b) / std::max(1.0 - b, 1e-12));
            else if (t < b) a = std::max(a, (b - t) / std::max(b, 1e-12));
        }
        a = std::clamp(a, 0.0, 1.0);
        for (int c = 0; c < 3; ++c) {
            const double b = std::clamp(double(below.pixels[i + c]), 0.0, 1.0);
            const double t = std::clamp(double(above.pixels[i + c]), 0.0, 1.0);
            out.pixels[i + c] = float(std::clamp(t - (1.0 - a) * b, 0.0, a));
        }
        out.pixels[i + 3] = float(a);
    }
    return out;
}

Image flattenLayers(const std::vector<Layer>& layers) {
    if (layers.empty()) return {};
    Image out(layers[0].image.width, layers[0].image.height);
    for (const Layer& l : layers) {
        if (l.image.width != out.width || l.image.height != out.height)
            throw RenderError("layer '" + l.name + "' is not the size of the others");
        for (std::size_t i = 0; i < out.pixels.size(); i += 4) {
            const float a = l.image.pixels[i + 3];
            for (int c = 0; c < 4; ++c) out.pixels[i + c] = l.image.pixels[i + c] + (1.0f - a) * out.pixels[i + c];
        }
    }
    return out;
}

bool isLayeredImageExtension(const std::string& path) {
    const std::string e = lowerExtension(path);
    return e == ".tif" || e == ".tiff" || e == ".exr";
}

void writeLayeredImage(const std::string& path, const std::vector<Layer>& layers, const std::string& sceneJson,
                       double dpi) {
    if (!isLayeredImageExtension(path))
        throw InputError(path + ": layers go into a .tif or .exr file (got '" + lowerExtension(path) + "')");
    if (layers.empty()) throw InputError(path + ": no layers to write");
    if (!(dpi >= 0 && dpi <= 10000)) throw InputError(path + ": dpi " + std::to_string(dpi) + " is not from 0 to 10000");
    const bool exr = lowerExtension(path) == ".exr";
    const std::filesystem::path tmp = temporaryImagePath(path);
    if (exr) writeLayeredExr(path, tmp, layers, sceneJson, dpi);
    else writeLayeredTiff(path, tmp, layers, sceneJson, dpi);
    moveIntoPlace(tmp, path);
}


std::vector<Layer> readLayeredImage(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw InputError(path + ": cannot open image: " + OIIO::geterror());
    std::vector<Layer> layers;
    for (int s = 0; in->seek_subimage(s, 0); ++s) {
        const OIIO::ImageSpec& spec = in->spec();
        if (spec.nchannels != 4) throw InputError(path + ": layer " + std::to_string(s) + " is not RGBA");
        std::vector<float> buf(std::size_t(spec.width) * spec.height * 4);
        if (!in->read_image(s, 0, 0, 4, OIIO::TypeDesc::FLOAT, buf.data()))
            throw InputError(path + ": cannot read layer " + std::to_string(s) + ": " + in->geterror());
        Layer l;
        l.name = spec.get_string_attribute("oiio:subimagename", spec.get_string_attribute("tiff:PageName"));
        l.image = Image(spec.width, spec.height);
        const std::size_t row = std::size_t(spec.width) * 4;
        for (int y = 0; y < spec.height; ++y)
            std::copy_n(&buf[std::size_t(y) * row], row, l.image.at(0, spec.height - 1 - y));
        layers.push_back(std::move(l));
    }
    if (layers.empty()) throw InputError(path + ": no layers");
    return layers;
}

} // namespace halo
