// Format detection and the public entry points of halo/VolumeIO.h.
#include "halo/VolumeIO.h"

#include "io/IoCommon.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace halo {

namespace {

enum class Kind { Nrrd, Nifti, Meta, Raw, VolVis, VoreenDat, Vvd, Dicom, Tiff };

bool folderHasTiff(const std::string& dir) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, fs::directory_options::skip_permission_denied, ec))
        if (io::isTiffName(e.path().filename().string())) return true;
    return false;
}

Kind detect(const std::string& path, const LoadOptions& o) {
    std::error_code ec;
    const auto st = fs::status(path, ec);
    if (ec || !fs::exists(st)) io::fail(path, "file not found");
    if (fs::is_directory(st)) return folderHasTiff(path) ? Kind::Tiff : Kind::Dicom;
    if (!fs::is_regular_file(st)) io::fail(path, "not a regular file");
    using io::endsWith;
    if (endsWith(path, ".nrrd") || endsWith(path, ".nhdr")) return Kind::Nrrd;
    if (endsWith(path, ".nii") || endsWith(path, ".nii.gz") || endsWith(path, ".hdr") || endsWith(path, ".hdr.gz"))
        return Kind::Nifti;
    if (endsWith(path, ".mha") || endsWith(path, ".mhd")) return Kind::Meta;
    if (endsWith(path, ".vvd")) return Kind::Vvd;
    if (endsWith(path, ".dat")) return io::looksLikeVoreenDat(path) ? Kind::VoreenDat : Kind::VolVis;
    if (io::isTiffName(path)) return Kind::Tiff;
    if (endsWith(path, ".dcm") || endsWith(path, ".ima") || endsWith(path, ".dicom")) return Kind::Dicom;
    if (endsWith(path, ".raw") || endsWith(path, ".raw.gz")) return Kind::Raw;
    // Sniff the content.
    const std::string h = io::readHead(path, 352);
    if (h.rfind("NRRD000", 0) == 0) return Kind::Nrrd;
    if (h.size() >= 348 && (h.compare(344, 4, std::string("n+1\0", 4)) == 0)) return Kind::Nifti;
    if (h.size() >= 12 && h.compare(4, 3, "n+2") == 0) return Kind::Nifti;
    if (h.size() >= 4 && (h.compare(0, 4, "II*\0") == 0 || h.compare(0, 4, std::string("MM\0*", 4)) == 0)) return Kind::Tiff;
    if (h.rfind("ObjectType", 0) == 0 || h.rfind("NDims", 0) == 0) return Kind::Meta;
    if (h.find("<VoreenData") != std::string::npos) return Kind::Vvd;
    if (io::looksLikeDicom(path)) return Kind::Dicom;
    if ((o.rawDims.x > 0 && !o.rawType.empty())) return Kind::Raw;
    try {
        io::parseRaw(path, o);
        return Kind::Raw;
    } catch (const InputError&) {
    }
    io::fail(path, "unknown volume format (expected DICOM, NRRD, NIfTI, MetaImage, raw with dims in the name, "
                   ".dat, .vvd or TIFF)");
}

io::Parsed parseSpecFormat(Kind k, const std::string& path, const LoadOptions& o) {
    switch (k) {
    case Kind::Nrrd: return io::parseNrrd(path, o);
    case Kind::Nifti: return io::parseNifti(path, o);
    case Kind::Meta: return io::parseMetaImage(path, o);
    case Kind::Raw: return io::parseRaw(path, o);
    case Kind::VolVis: return io::parseVolVisDat(path, o);
    case Kind::VoreenDat: return io::parseVoreenDat(path, o);
    case Kind::Vvd: return io::parseVoreenVvd(path, o);
    default: break;
    }
    io::fail(path, "internal: not a header format");
}

std::string num(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

} // namespace

VolumeInfo probeVolume(const std::string& path, const LoadOptions& o) {
    const Kind k = detect(path, o);
    if (k == Kind::Dicom) return io::probeDicom(path, o);
    if (k == Kind::Tiff) return io::probeTiff(path, o);
    return parseSpecFormat(k, path, o).info;
}

Volume loadVolume(const std::string& path, const LoadOptions& o, VolumeInfo* info) {
    const Kind k = detect(path, o);
    VolumeInfo local;
    Volume v;
    if (k == Kind::Dicom) {
        v = io::loadDicom(path, o, local);
    } else if (k == Kind::Tiff) {
        v = io::loadTiff(path, o, local);
    } else {
        io::Parsed p = parseSpecFormat(k, path, o);
        v = io::loadSpec(p, o);
        local = std::move(p.info);
    }
    local.colorScalar = o.colorScalar;
    local.type = v.type();
    v.origin = local.origin;
    v.orientationKnown = local.orientationKnown;
    if (o.downsample > 1)
        local.notes.push_back("downsampled by " + std::to_string(o.downsample) + " (box filter) from " +
                              std::to_string(local.dims.x) + "x" + std::to_string(local.dims.y) + "x" +
                              std::to_string(local.dims.z));
    if (info) *info = std::move(local);
    return v;
}

std::vector<DicomSeriesInfo> listDicomSeries(const std::string& path, std::vector<std::string>* notes) {
    return io::listDicom(path, notes);
}

std::string formatDicomSeries(const std::vector<DicomSeriesInfo>& list) {
    std::string out;
    char line[160];
    for (std::size_t i = 0; i < list.size(); ++i) {
        const DicomSeriesInfo& s = list[i];
        std::string date = s.date;
        if (date.size() == 8) date = date.substr(0, 4) + "-" + date.substr(4, 2) + "-" + date.substr(6, 2);
        std::string patient = s.patient;
        std::replace(patient.begin(), patient.end(), '^', ' ');
        std::snprintf(line, sizeof line, "%3zu  %-4s %4d slices of %4d x %-4d  %-10s  ", i + 1,
                      s.modality.empty() ? "?" : s.modality.c_str(), s.slices, s.size.x, s.size.y,
                      date.empty() ? "-" : date.c_str());
        out += line;
        out += (patient.empty() ? std::string("-") : patient) + "  |  " + (s.study.empty() ? "-" : s.study) + "  |  #" +
               std::to_string(s.number) + " " + (s.description.empty() ? "-" : s.description) + "\n";
        out += "     " + s.uid + "  " + s.folder + "\n";
    }
    return out;
}

std::string pickDicomSeries(const std::string& path, const std::string& which) {
    const std::vector<DicomSeriesInfo> list = listDicomSeries(path);
    const bool number = !which.empty() && which.size() < 6 && std::all_of(which.begin(), which.end(), [](unsigned char c) { return std::isdigit(c); });
    if (number) {
        const int n = std::stoi(which);
        if (n >= 1 && n <= int(list.size())) return list[std::size_t(n - 1)].uid;
    }
    for (const DicomSeriesInfo& s : list)
        if (s.uid == which) return s.uid;
    throw InputError(path + ": no series '" + which + "' (it holds " + std::to_string(list.size()) +
                     (list.size() == 1 ? " series: 1" : " series: 1 to " + std::to_string(list.size())) +
                     ", or a SeriesInstanceUID; --list-series shows them)");
}

int suggestDownsample(const VolumeInfo& info, int maxTextureSize, std::size_t maxBytes) {
    for (int f = 1; f <= 4096; ++f) {
        const glm::ivec3 d = (info.dims + glm::ivec3(f - 1)) / f;
        const double bytes = static_cast<double>(d.x) * d.y * d.z * static_cast<double>(voxelSize(info.type));
        if (d.x <= maxTextureSize && d.y <= maxTextureSize && d.z <= maxTextureSize && bytes <= static_cast<double>(maxBytes))
            return f;
    }
    return 4096;
}

std::string orientationCode(const glm::dmat3& d) {
    std::string code;
    for (int c = 0; c < 3; ++c) {
        const glm::dvec3 v = d[c];
        int a = 0;
        for (int i = 1; i < 3; ++i)
            if (std::abs(v[i]) > std::abs(v[a])) a = i;
        const char pos[3] = {'L', 'P', 'S'}, neg[3] = {'R', 'A', 'I'};
        char ch = v[a] >= 0 ? pos[a] : neg[a];
        const double len = glm::length(v);
        if (len > 0 && std::abs(v[a]) / len < 0.99) ch = static_cast<char>(std::tolower(ch));
        code += ch;
    }
    return code;
}

std::string formatVolumeInfo(const Volume& v, const VolumeInfo& info) {
    std::string s;
    auto line = [&](const char* key, const std::string& value) {
        std::string k = std::string(key) + ":";
        k.resize(std::max<std::size_t>(k.size(), 13), ' ');
        s += k + value + "\n";
    };
    const glm::ivec3 d = v.dims();
    const glm::dvec3 sp = v.spacing(), ex = v.extent();
    line("file", info.path.empty() ? v.source : info.path);
    line("format", info.format);
    std::string dims = std::to_string(d.x) + " x " + std::to_string(d.y) + " x " + std::to_string(d.z);
    if (info.downsample > 1)
        dims += "  (downsampled by " + std::to_string(info.downsample) + " from " + std::to_string(info.dims.x) + " x " +
                std::to_string(info.dims.y) + " x " + std::to_string(info.dims.z) + ")";
    line("dimensions", dims);
    line("spacing", num(sp.x) + " x " + num(sp.y) + " x " + num(sp.z) + " mm");
    line("extent", num(ex.x) + " x " + num(ex.y) + " x " + num(ex.z) + " mm");
    std::string type = voxelTypeName(v.type());
    if (!info.sourceType.empty()) type += "  (stored: " + info.sourceType + ")";
    line("type", type);
    if (info.rescaleSlope != 1 || info.rescaleIntercept != 0)
        line("rescale", "slope " + num(info.rescaleSlope) + ", intercept " + num(info.rescaleIntercept));
    std::string range = num(v.minValue()) + " .. " + num(v.maxValue());
    if (v.nonFiniteCount()) range += "  (" + std::to_string(v.nonFiniteCount()) + " non-finite voxels)";
    line("value range", range);
    if (v.hasColor()) line("colour", "RGB, 8 bits a component; the values above are its " + std::string(colorScalarName(info.colorScalar)));
    line("modality", v.modality.empty() ? (info.modality.empty() ? "unknown" : info.modality) : v.modality);
    const glm::dmat3 m = v.direction();
    const std::string code = orientationCode(m);
    const char* names[3] = {"i", "j", "k"};
    std::string o = code + "  (";
    for (int c = 0; c < 3; ++c) {
        if (c) o += ", ";
        o += std::string(names[c]) + " -> (" + num(m[c].x) + ", " + num(m[c].y) + ", " + num(m[c].z) + ")";
    }
    o += " in LPS)";
    // An assumed orientation is not printed as if it were the file's: the letters would look as
    // certain as a DICOM series' and a mirrored figure could follow unnoticed.
    if (!v.orientationKnown) o = "unknown (the file stores none; " + code + " assumed)";
    line("orientation", o);
    line("origin", num(info.origin.x) + ", " + num(info.origin.y) + ", " + num(info.origin.z) + " mm (LPS)");
    if (!info.seriesUid.empty()) line("series", info.seriesUid);
    for (const auto& n : info.notes) line("note", n);
    return s;
}

} // namespace halo
