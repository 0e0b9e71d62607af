#include "ColorProfile.h"

#include "halo/Error.h"
#include "halo/Image.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <lcms2.h>
#include <tiffio.h>

namespace halo {

namespace detail {

namespace {

// LittleCMS reports through a global handler; our errors say what went wrong themselves.
void quietLcms() {
    static const bool once = [] { cmsSetLogErrorHandler(nullptr); return true; }();
    (void)once;
}

std::string colorSpaceName(cmsColorSpaceSignature s) {
    switch (s) {
    case cmsSigRgbData: return "RGB";
    case cmsSigGrayData: return "grey";
    case cmsSigLabData: return "Lab";
    case cmsSigXYZData: return "XYZ";
    case cmsSigCmykData: return "CMYK";
    default: return "not RGB, CMYK or grey";
    }
}

std::string deviceClassName(cmsProfileClassSignature c) {
    switch (c) {
    case cmsSigInputClass: return "an input (scanner, camera) profile";
    case cmsSigDisplayClass: return "a display profile";
    case cmsSigOutputClass: return "an output profile";
    case cmsSigLinkClass: return "a device link";
    case cmsSigAbstractClass: return "an abstract profile";
    case cmsSigColorSpaceClass: return "a colour space profile";
    case cmsSigNamedColorClass: return "a named colour profile";
    default: return "of an unknown class";
    }
}

} // namespace

const std::vector<unsigned char>& srgbIccProfile() {
    static const std::vector<unsigned char> bytes = [] {
        quietLcms();
        cmsHPROFILE p = cmsCreate_sRGBProfile();
        if (!p) throw RenderError("LittleCMS cannot make the sRGB profile");
        // Version 2: libpng, older Photoshop and many viewers read v2 profiles best; LittleCMS
        // then stores the tone curves as v2 curves.
        cmsSetProfileVersion(p, 2.1);
        cmsSetHeaderFlags(p, cmsEmbeddedProfileTrue);  // it only ever travels inside a figure
        cmsUInt32Number n = 0;
        std::vector<unsigned char> b;
        if (cmsSaveProfileToMem(p, nullptr, &n) && n > 0) {
            b.resize(n);
            if (!cmsSaveProfileToMem(p, b.data(), &n)) b.clear();
        }
        cmsCloseProfile(p);
        if (b.size() < 128) throw RenderError("LittleCMS cannot save the sRGB profile");
        // The header's creation date (bytes 24-35, six big-endian 16-bit numbers) is the same
        // always, so the same scene gives the same PNG, byte for byte. A v2 profile has no ID
        // (an MD5 of the bytes) to go stale.
        const uint16_t date[6] = {2026, 1, 1, 0, 0, 0};
        for (int k = 0; k < 6; ++k) { b[24 + 2 * k] = (unsigned char)(date[k] >> 8); b[25 + 2 * k] = (unsigned char)(date[k] & 0xff); }
        return b;
    }();
    return bytes;
}

CmykSeparation::CmykSeparation(const std::string& path) {
    quietLcms();
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such colour profile");
    if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, not a colour profile");
    std::ifstream in(path, std::ios::binary);
    bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) throw InputError(path + ": cannot read the colour profile");
    cmsHPROFILE out = cmsOpenProfileFromMem(bytes_.data(), cmsUInt32Number(bytes_.size()));
    if (!out) throw InputError(path + ": not an ICC colour profile");
    const cmsColorSpaceSignature space = cmsGetColorSpace(out);
    const cmsProfileClassSignature cls = cmsGetDeviceClass(out);
    std::string why;
    if (space != cmsSigCmykData) why = "not a CMYK profile (its colour space is " + colorSpaceName(space) + ")";
    else if (cls != cmsSigOutputClass) why = "not an output (printer) profile but " + deviceClassName(cls);
    else if (!cmsIsIntentSupported(out, INTENT_PERCEPTUAL, LCMS_USED_AS_OUTPUT))
        why = "has no table for the perceptual intent";
    if (!why.empty()) {
        cmsCloseProfile(out);
        throw InputError(path + ": " + why);
    }
    cmsHPROFILE srgb = cmsCreate_sRGBProfile();
    transform_ = cmsCreateTransform(srgb, TYPE_RGB_FLT, out, TYPE_CMYK_16, INTENT_PERCEPTUAL,
                                    cmsFLAGS_BLACKPOINTCOMPENSATION);
    cmsCloseProfile(srgb);
    cmsCloseProfile(out);
    if (!transform_) throw InputError(path + ": LittleCMS cannot separate sRGB to this profile");
}

CmykSeparation::~CmykSeparation() {
    if (transform_) cmsDeleteTransform(static_cast<cmsHTRANSFORM>(transform_));
}

void CmykSeparation::separate(const float* rgb, std::size_t n, uint16_t* cmyk) const {
    cmsDoTransform(static_cast<cmsHTRANSFORM>(transform_), rgb, cmyk, cmsUInt32Number(n));
}

CmykTiffWriter::CmykTiffWriter(const std::string& path, const std::string& tmp, int width, int height, int bits,
                               double dpi, const CmykSeparation& separation, const std::string& description)
    : width_(width), bits_(bits), sep_(separation) {
    t_ = TIFFOpen(tmp.c_str(), "w");
    if (!t_) throw InputError(path + ": cannot write image (cannot create " + tmp + ")");
    TIFFSetField(t_, TIFFTAG_IMAGEWIDTH, uint32_t(width));
    TIFFSetField(t_, TIFFTAG_IMAGELENGTH, uint32_t(height));
    TIFFSetField(t_, TIFFTAG_BITSPERSAMPLE, uint16_t(bits));
    TIFFSetField(t_, TIFFTAG_SAMPLESPERPIXEL, uint16_t(4));
    TIFFSetField(t_, TIFFTAG_PHOTOMETRIC, uint16_t(PHOTOMETRIC_SEPARATED));
    TIFFSetField(t_, TIFFTAG_INKSET, uint16_t(INKSET_CMYK));
    TIFFSetField(t_, TIFFTAG_PLANARCONFIG, uint16_t(PLANARCONFIG_CONTIG));
    TIFFSetField(t_, TIFFTAG_COMPRESSION, uint16_t(COMPRESSION_ADOBE_DEFLATE));
    TIFFSetField(t_, TIFFTAG_ROWSPERSTRIP, uint32_t(16));
    TIFFSetField(t_, TIFFTAG_SOFTWARE, "Halo Studio");
    if (!description.empty()) TIFFSetField(t_, TIFFTAG_IMAGEDESCRIPTION, description.c_str());
    if (dpi > 0) {
        TIFFSetField(t_, TIFFTAG_XRESOLUTION, float(dpi));
        TIFFSetField(t_, TIFFTAG_YRESOLUTION, float(dpi));
        TIFFSetField(t_, TIFFTAG_RESOLUTIONUNIT, uint16_t(RESUNIT_INCH));
    }
    const auto& icc = sep_.profile();
    TIFFSetField(t_, TIFFTAG_ICCPROFILE, uint32_t(icc.size()), icc.data());
    inks_.resize(std::size_t(width) * 4);
    row_.resize(std::size_t(width) * 4 * (bits == 16 ? 2 : 1));
}

CmykTiffWriter::~CmykTiffWriter() {
    if (t_) TIFFClose(t_);
}

void CmykTiffWriter::writeRows(int first, int rows, const float* rgb) {
    for (int y = 0; y < rows; ++y) {
        sep_.separate(rgb + std::size_t(y) * width_ * 3, std::size_t(width_), inks_.data());
        if (bits_ == 16) std::memcpy(row_.data(), inks_.data(), row_.size());
        else
            for (std::size_t i = 0; i < inks_.size(); ++i) row_[i] = (unsigned char)((inks_[i] * 255u + 32767u) / 65535u);
        if (TIFFWriteScanline(t_, row_.data(), uint32_t(first + y), 0) < 0)
            throw InputError("cannot write row " + std::to_string(first + y) + " of the CMYK image");
    }
}

void CmykTiffWriter::close() {
    if (!t_) return;
    const bool ok = TIFFWriteDirectory(t_);
    TIFFClose(t_);
    t_ = nullptr;
    if (!ok) throw InputError("cannot write the CMYK image");
}

} // namespace detail

void checkCmykProfile(const std::string& path) { detail::CmykSeparation check(path); }

} // namespace halo
