#pragma once
// Float RGBA images as the renderers produce them, and writing them through OpenImageIO.
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace halo {

/// Premultiplied RGBA float image, rows bottom-up (GL order).
struct Image {
    int width = 0, height = 0;
    std::vector<float> pixels;  ///< 4 floats per pixel
    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * h * 4, 0.0f) {}
    float* at(int x, int y) { return &pixels[(std::size_t(y) * width + x) * 4]; }
    const float* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * 4]; }
};

struct ImageWriteOptions {
    /// 8 or 16 for PNG and TIFF; EXR is always half float; JPEG is always 8.
    int bits = 8;
    /// Keep the alpha channel (transparent background). JPEG cannot: it is composited over white.
    bool alpha = false;
    /// Stored in the file's metadata (key "HaloStudio:Scene") so the figure can be reopened.
    std::string sceneJson;
    /// Print resolution in dots per inch written into the file (PNG pHYs, TIFF XResolution,
    /// YResolution and ResolutionUnit, JPEG's JFIF density, EXR attributes XResolution,
    /// YResolution and HaloStudio:DPI); 0 writes none.
    double dpi = 0;
    /// Embed the sRGB colour profile (PNG iCCP, TIFF ICC tag, JPEG APP2) in 8- and 16-bit files.
    /// EXR holds none (OpenImageIO has no ICC attribute for it).
    bool srgbProfile = true;
    /// TIFF only: when set, the figure is separated to CMYK through LittleCMS with this output
    /// profile (an .icc file), rendering intent perceptual with black point compensation, and
    /// the profile is embedded instead of sRGB. CMYK has no alpha: a transparent figure is
    /// flattened over white (the paper) first. Any other extension is an InputError.
    std::string cmykProfile;
};

/// Throws InputError naming the file when it cannot serve as ImageWriteOptions::cmykProfile:
/// missing, not an ICC profile, not CMYK, not an output profile. To check before rendering.
void checkCmykProfile(const std::string& path);

/// Writes by the file's extension: .png, .tif/.tiff, .exr, .jpg/.jpeg. Throws InputError naming
/// the file when the extension is unknown or the write fails. Written atomically.
void writeImage(const std::string& path, const Image& img, const ImageWriteOptions& opt = {});
/// Writes an image band by band, top to bottom, so a figure larger than memory allows never
/// exists whole (TiledRender.h). Written to a temporary file and moved into place by finish();
/// destroyed unfinished (an error, a cancel), it leaves nothing behind. Throws InputError.
class ImageWriter {
public:
    ImageWriter(const std::string& path, int width, int height, const ImageWriteOptions& opt = {});
    ~ImageWriter();
    ImageWriter(const ImageWriter&) = delete;
    ImageWriter& operator=(const ImageWriter&) = delete;
    /// The next rows of the file: a band of the image's width, bottom-up like every Image, its
    /// top row being the next row from the top.
    void writeBand(const Image& band);
    int rowsLeft() const;
    void finish();

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

/// Reads an image written by writeImage (or any OIIO-readable RGB/RGBA image) as premultiplied
/// RGBA float, bottom-up. Throws InputError.
Image readImage(const std::string& path, std::string* sceneJson = nullptr);
/// True when the extension is one writeImage accepts.
bool isSupportedImageExtension(const std::string& path);

struct ImageDifference {
    double rmse = 0;      ///< over all channels
    double maxAbs = 0;    ///< largest channel difference
    int maxX = 0, maxY = 0;
    double ssim = 1;      ///< mean SSIM of the luminance (8x8 windows, stride 4)
    double stripe = 0;    ///< stripeMeasure(a, b), in 1/255
};
/// What thin structured differences (lines, stripes) cannot hide from: the 99.5th percentile of
/// |high-pass(a) - high-pass(b)| of the luminance over white, where high-pass is the image minus
/// its 5x5 box blur, in units of 1/255. A global RMSE averages a 1-pixel line away; this does not,
/// and a smooth change of brightness leaves it near 0.
double stripeMeasure(const Image& a, const Image& b);
/// Averages factor x factor blocks (the size must divide). Throws RenderError.
Image boxDownsample(const Image& img, int factor);
/// Compares two images of the same size. Throws RenderError on a size mismatch.
ImageDifference compareImages(const Image& a, const Image& b);
/// |a - b| * gain as an image, for failure reports.
Image differenceImage(const Image& a, const Image& b, float gain = 10.0f);
/// Composites a premultiplied image over an opaque straight colour.
Image overBackground(const Image& img, glm::dvec3 rgb);

} // namespace halo
