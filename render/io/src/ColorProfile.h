#pragma once
// Colour profiles of the written figures, through LittleCMS: the sRGB profile every 8- and
// 16-bit PNG, TIFF and JPEG carries (made by LittleCMS, not read from a file, so no profile
// file ships with the program), and the separation of a figure to CMYK with a user's output
// profile (ImageWriteOptions::cmykProfile).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace halo::detail {

/// The sRGB IEC 61966-2.1 profile as ICC bytes (version 2.1, for the widest support by readers).
const std::vector<unsigned char>& srgbIccProfile();

/// sRGB -> a CMYK output profile, perceptual intent with black point compensation.
class CmykSeparation {
public:
    /// Throws InputError naming `profilePath` when it is missing, not an ICC profile, not CMYK,
    /// not an output (printer) profile, or has no perceptual table to print with.
    explicit CmykSeparation(const std::string& profilePath);
    ~CmykSeparation();
    CmykSeparation(const CmykSeparation&) = delete;
    CmykSeparation& operator=(const CmykSeparation&) = delete;
    /// n pixels of straight, opaque RGB floats in [0, 1] to n x 4 inks (0: none), 16 bit.
    void separate(const float* rgb, std::size_t n, uint16_t* cmyk) const;
    /// The profile file's bytes, to embed.
    const std::vector<unsigned char>& profile() const { return bytes_; }

private:
    void* transform_ = nullptr;  // cmsHTRANSFORM
    std::vector<unsigned char> bytes_;
};

} // namespace halo::detail

struct tiff;

namespace halo::detail {

/// A CMYK TIFF written row by row through libtiff (OpenImageIO 2.4 separates with its own
/// naive formula, without a profile): PhotometricInterpretation separated, InkSet CMYK, the
/// output profile embedded, 8 or 16 bits, deflate, the resolution in dots per inch.
class CmykTiffWriter {
public:
    /// Throws InputError naming `path` (the file the user asked for; `tmp` is where it goes);
    /// writeRows and close throw InputError saying what failed, for the caller to name the file.
    CmykTiffWriter(const std::string& path, const std::string& tmp, int width, int height, int bits, double dpi,
                   const CmykSeparation& separation, const std::string& description);
    ~CmykTiffWriter();
    CmykTiffWriter(const CmykTiffWriter&) = delete;
    CmykTiffWriter& operator=(const CmykTiffWriter&) = delete;
    /// `rows` rows of straight opaque RGB floats, top-down, from file row `first`.
    void writeRows(int first, int rows, const float* rgb);
    /// Throws InputError when the file cannot be finished.
    void close();

private:
    tiff* t_ = nullptr;
    int width_ = 0, bits_ = 8;
    const CmykSeparation& sep_;
    std::vector<uint16_t> inks_;
    std::vector<unsigned char> row_;
};

} // namespace halo::detail
