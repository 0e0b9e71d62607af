// TIFF stacks through OpenImageIO: a folder of single-image TIFFs (natural name order), or one
// multi-page TIFF. Spacing from ImageJ's description / resolution tags where present.
#include "io/IoCommon.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;

namespace halo::io {

namespace {

bool naturalLess(const std::string& a, const std::string& b) {
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
            std::size_t i2 = i, j2 = j;
            while (i2 < a.size() && a[i2] == '0') ++i2;
            while (j2 < b.size() && b[j2] == '0') ++j2;
            std::size_t ie = i2, je = j2;
            while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
            while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
            if (ie - i2 != je - j2) return ie - i2 < je - j2;
            const int c = a.compare(i2, ie - i2, b, j2, je - j2);
            if (c != 0) return c < 0;
            i = ie, j = je;
        } else {
            if (a[i] != b[j]) return a[i] < b[j];
            ++i, ++j;
        }
    }
    return a.size() - i < b.size() - j;
}

struct Stack {
    VolumeInfo info;
    std::vector<std::string> files; // a folder's files, or the one multi-page file
    bool multipage = false;
    int channels = 1;
    OIIO::TypeDesc readType;
    SampleType sample = SampleType::UInt8;
};

std::unique_ptr<OIIO::ImageInput> openImage(const std::string& messageFile, const std::string& path) {
    regularFileSize(messageFile, path);
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        std::string e = OIIO::geterror();
        fail(messageFile, "cannot read TIFF '" + path + "': " + (e.empty() ? "unknown error" : e));
    }
    return in;
}

void spacingFromSpec(const OIIO::ImageSpec& spec, VolumeInfo& info) {
    const std::string desc = spec.get_string_attribute("ImageDescription");
    const float xr = spec.get_float_attribute("XResolution", 0.f);
    const float yr = spec.get_float_attribute("YResolution", 0.f);
    const std::string unit = lower(spec.get_string_attribute("ResolutionUnit"));
    double toMm = 0;
    if (desc.rfind("ImageJ=", 0) == 0) {
        auto value = [&](const std::string& key) -> std::string {
            const auto p = desc.find("\n" + key + "=");
            if (p == std::string::npos) return {};
            const auto e = desc.find('\n', p + 1);
            return trim(desc.substr(p + key.size() + 2, e == std::string::npos ? std::string::npos : e - p - key.size() - 2));
        };
        const std::string u = lower(value("unit"));
        toMm = u == "mm" ? 1.0 : (u == "micron" || u == "um" || u == "\\u00B5m" || u == "µm") ? 1e-3 : u == "cm" ? 10.0 : 0.0;
        if (toMm > 0) {
            if (auto z = parseDouble(value("spacing")); z && std::isfinite(*z) && *z > 0) info.spacing.z = *z * toMm;
        }
    } else if (unit == "cm") {
        toMm = 10.0;
    } else if (unit == "mm") {
        toMm = 1.0;
    }
    if (toMm > 0 && std::isfinite(xr) && std::isfinite(yr) && xr > 0 && yr > 0) {
        info.spacing.x = toMm / xr;
        info.spacing.y = toMm / yr;
    } else {
        info.notes.push_back("TIFF: pixel spacing not stored; 1 mm assumed");
    }
}

Stack planStack(const std::string& path) {
    Stack s;
    s.info.path = path;
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
        for (const auto& e : fs::directory_iterator(path, fs::directory_options::skip_permission_denied, ec)) {
            const std::string n = e.path().filename().string();
            std::error_code ec2;
            if (!n.empty() && n[0] != '.' && e.is_regular_file(ec2) && isTiffName(n)) s.files.push_back(e.path().string());
            if (s.files.size() > 100000) fail(path, "more than 100000 TIFF files");
        }
        if (s.files.empty()) fail(path, "folder holds no TIFF files");
        std::sort(s.files.begin(), s.files.end(), [](const std::string& a, const std::string& b) {
            return naturalLess(fs::path(a).filename().string(), fs::path(b).filename().string());
        });
        s.info.format = "TIFF stack (folder of " + std::to_string(s.files.size()) + " files)";
    } else {
        s.files.push_back(path);
        s.multipage = true;
    }
    auto in = openImage(path, s.files[0]);
    const OIIO::ImageSpec spec = in->spec();
    int pages = 1;
    if (s.multipage) {
        while (pages < 100000 && in->seek_subimage(pages, 0)) ++pages;
        s.info.format = "TIFF (" + std::to_string(pages) + " pages)";
        if (pages == 1) s.info.notes.push_back("single-page TIFF; open the folder for a stack of files");
    }
    if (spec.depth > 1) fail(path, "3D (tiled volume) TIFF is not supported");
    const std::int64_t nz = s.multipage ? pages : static_cast<std::int64_t>(s.files.size());
    s.channels = spec.nchannels;
    if (s.channels < 1) fail(path, "TIFF has no channels");
    // RGB and RGBA pages of 8 or 16 bits load as a colour volume; other channel counts take the first.
    s.info.color = (s.channels == 3 || s.channels == 4) &&
                   (spec.format.basetype == OIIO::TypeDesc::UINT8 || spec.format.basetype == OIIO::TypeDesc::UINT16);
    if (s.channels > 1 && !s.info.color)
        s.info.notes.push_back("TIFF has " + std::to_string(s.channels) + " channels; the first is loaded");
    switch (spec.format.basetype) {
    case OIIO::TypeDesc::UINT8: s.readType = OIIO::TypeDesc::UINT8; s.sample = SampleType::UInt8; break;
    case OIIO::TypeDesc::UINT16: s.readType = OIIO::TypeDesc::UINT16; s.sample = SampleType::UInt16; break;
    case OIIO::TypeDesc::INT16: case OIIO::TypeDesc::INT8: s.readType = OIIO::TypeDesc::INT16; s.sample = SampleType::Int16; break;
    default: s.readType = OIIO::TypeDesc::FLOAT; s.sample = SampleType::Float32; break;
    }
    checkedVoxelCount(path, spec.width, spec.height, nz, sampleSize(s.sample));
    // Compressed TIFF expands at most a few thousand times; refuse headers that claim more.
    std::uint64_t fileBytes = 0;
    for (const auto& f : s.files) fileBytes += regularFileSize(path, f);
    const double claimed = static_cast<double>(spec.width) * spec.height * static_cast<double>(nz) * s.channels *
                           static_cast<double>(spec.format.size());
    if (claimed > static_cast<double>(fileBytes) * 3000.0 + 65536.0)
        fail(path, "TIFF claims " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + "x" +
                       std::to_string(nz) + " pixels, more than its " + std::to_string(fileBytes) + " bytes can hold");
    s.info.dims = glm::ivec3(spec.width, spec.height, static_cast<int>(nz));
    s.info.sourceType = spec.format.c_str();
    s.info.type = s.info.color ? VoxelType::UInt8 : *chooseVoxelType(s.sample, 1, 0, std::nullopt);
    if (s.info.color) s.info.sourceType += s.channels == 4 ? " RGBA" : " RGB";
    spacingFromSpec(spec, s.info);
    checkSpacing(path, s.info.spacing);
    // Image rows run top to bottom: index j points down (patient-agnostic; LPS identity).
    s.info.notes.push_back("TIFF carries no patient orientation; axes taken as LPS");
    return s;
}

} // namespace

bool isTiffName(const std::string& path) { return endsWith(path, ".tif") || endsWith(path, ".tiff"); }

VolumeInfo probeTiff(const std::string& path, const LoadOptions&) { return planStack(path).info; }

Volume loadTiff(const std::string& path, const LoadOptions& o, VolumeInfo& info) {
    Stack s = planStack(path);
    info = s.info;
    info.downsample = o.downsample;
    const glm::ivec3 d = info.dims;
    const std::size_t n = static_cast<std::size_t>(d.x) * d.y;
    if (n * s.channels * sampleSize(s.sample) > std::min<std::size_t>(o.maxBytes, std::size_t(4) << 30))
        fail(path, "one TIFF page is larger than the memory limit");
    const int channels = s.info.color ? s.channels : 1;
    std::vector<std::uint8_t> buf(n * sampleSize(s.sample) * std::size_t(channels));
    VolumeBuilder b(path, d, info.type, info.spacing, o);
    std::unique_ptr<OIIO::ImageInput> in;
    for (int z = 0; z < d.z; ++z) {
        const std::string& file = s.multipage ? s.files[0] : s.files[static_cast<std::size_t>(z)];
        if (!in || !s.multipage) in = openImage(path, file);
        const int sub = s.multipage ? z : 0;
        if (!in->seek_subimage(sub, 0)) fail(path, "cannot read page " + std::to_string(z) + " of '" + file + "'");
        const OIIO::ImageSpec& spec = in->spec();
        if (spec.width != d.x || spec.height != d.y || spec.depth > 1)
            fail(path, "'" + file + "' page " + std::to_string(sub) + " is " + std::to_string(spec.width) + "x" +
                           std::to_string(spec.height) + ", the stack is " + std::to_string(d.x) + "x" + std::to_string(d.y));
        // OIIO may return true yet log errors (e.g. strips missing from a truncated file).
        if (spec.nchannels != s.channels)
            fail(path, "'" + file + "' page " + std::to_string(sub) + " has " + std::to_string(spec.nchannels) +
                           " channels, the stack " + std::to_string(s.channels));
        const bool ok = in->read_image(sub, 0, 0, channels, s.readType, buf.data());
        const std::string e = in->geterror();
        if (!ok || !e.empty()) fail(path, "cannot read '" + file + "': " + (e.empty() ? "unknown error" : e.substr(0, 300)));
        if (s.info.color) b.addColorSlice(buf.data(), s.sample, false, channels);
        else b.addSlice(buf.data(), s.sample, false);
    }
    Volume v = b.finish();
    v.setDirection(info.direction);
    v.source = path;
    return v;
}

} // namespace halo::io
