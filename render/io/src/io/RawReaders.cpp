// Headerless raw volumes (dims and type in the file name or given), Stanford/VolVis binary .dat,
// and Voreen's .dat (text) and .vvd (XML, parsed with tinyxml2) headers.
#include "io/IoCommon.h"
#include "io/TextHeader.h"

#include <tinyxml2.h>

#include <filesystem>

namespace halo::io {

namespace {

/// Headerless formats: the file must hold exactly the voxels (plus the given offset).
void requireExactSize(const RawSpec& s, const std::string& what) {
    const DataPiece& p = s.pieces.front();
    if (p.encoding != Encoding::Raw) return;
    const std::uint64_t size = regularFileSize(s.file, p.path);
    const std::uint64_t need = p.fileOffset + p.bytes;
    if (size != need)
        fail(s.file, std::string(p.path == s.file ? "the file" : "'" + p.path + "'") + " holds " +
                         std::to_string(size) + " bytes but " + what + " needs " + std::to_string(need) +
                         (p.fileOffset ? " (with an offset of " + std::to_string(p.fileOffset) + ")" : ""));
}

std::string describe(glm::ivec3 d, SampleType t) {
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z) + " " + sampleTypeName(t);
}

} // namespace

Parsed parseRaw(const std::string& path, const LoadOptions& o) {
    Parsed p;
    p.info.path = path;
    p.info.format = "raw";
    p.spec.file = path;
    const bool gz = endsWith(path, ".gz");

    // From the name: tokens separated by _ - . such as "103x94x161", "uint8", "be".
    std::string stem = std::filesystem::path(path).filename().string();
    std::optional<glm::ivec3> nameDims;
    std::optional<SampleType> nameType;
    std::optional<bool> nameBig;
    {
        std::string tok;
        std::vector<std::string> toks;
        for (char c : stem) {
            if (c == '_' || c == '-' || c == '.') {
                if (!tok.empty()) toks.push_back(tok);
                tok.clear();
            } else {
                tok += c;
            }
        }
        if (!tok.empty()) toks.push_back(tok);
        for (const auto& t : toks) {
            const std::string l = lower(t);
            if (!nameType)
                if (auto st = sampleTypeFromName(l); st && l != "char" && l != "int" && l != "byte") nameType = st;
            if (l == "be" || l == "bigendian" || l == "msb") nameBig = true;
            if (l == "le" || l == "littleendian" || l == "lsb") nameBig = false;
            // WxHxD
            std::vector<std::int64_t> nums;
            std::size_t i = 0;
            bool ok = !l.empty();
            while (ok && i < l.size()) {
                std::size_t j = i;
                while (j < l.size() && std::isdigit(static_cast<unsigned char>(l[j]))) ++j;
                if (j == i || j - i > 10) { ok = false; break; }
                nums.push_back(std::stoll(l.substr(i, j - i)));
                if (j < l.size() && l[j] != 'x') { ok = false; break; }
                i = j + (j < l.size() ? 1 : 0);
                if (j < l.size() && i >= l.size()) ok = false; // trailing 'x'
            }
            if (ok && nums.size() == 3 && !nameDims) {
                checkedVoxelCount(path, nums[0], nums[1], nums[2], 1);
                nameDims = glm::ivec3(static_cast<int>(nums[0]), static_cast<int>(nums[1]), static_cast<int>(nums[2]));
            }
        }
    }
    glm::ivec3 dims(0);
    if (o.rawDims.x > 0 && o.rawDims.y > 0 && o.rawDims.z > 0) dims = o.rawDims;
    else if (nameDims) dims = *nameDims;
    else fail(path, "raw file: dimensions are neither in the name (like name_256x256x128_uint8.raw) nor given");
    if (!o.rawType.empty()) {
        const auto st = sampleTypeFromName(o.rawType);
        if (!st) fail(path, "unknown raw type '" + o.rawType + "'");
        p.spec.sample = *st;
    } else if (nameType) {
        p.spec.sample = *nameType;
    } else {
        fail(path, "raw file: voxel type is neither in the name (like _uint8, _int16, _float32) nor given");
    }
    p.spec.bigEndian = nameBig.value_or(o.rawBigEndian);
    checkedVoxelCount(path, dims.x, dims.y, dims.z, sampleSize(p.spec.sample));
    p.spec.dims = dims;
    p.info.dims = dims;
    glm::dvec3 spacing(1.0);
    if (o.rawSpacing.x > 0 && o.rawSpacing.y > 0 && o.rawSpacing.z > 0) spacing = o.rawSpacing;
    else p.info.notes.push_back("raw file: spacing not stored; 1 mm assumed");
    checkSpacing(path, spacing);
    p.info.spacing = spacing;
    DataPiece piece;
    piece.path = path;
    piece.encoding = gz ? Encoding::Zlib : Encoding::Raw;
    if (gz) piece.skip = o.rawOffset;
    else piece.fileOffset = o.rawOffset;
    p.spec.pieces.push_back(piece);
    distributeBytes(p.spec);
    requireExactSize(p.spec, describe(dims, p.spec.sample));
    validateSpec(p.spec);
    if (gz) p.info.format += " (gzip)";
    fillTypeInfo(p);
    return p;
}

Parsed parseVolVisDat(const std::string& path, const LoadOptions&) {
    File f(path, path);
    unsigned char h[6];
    if (f.read(h, 6) != 6) fail(path, "file too short for a VolVis .dat header (6 bytes)");
    const int nx = h[0] | (h[1] << 8), ny = h[2] | (h[3] << 8), nz = h[4] | (h[5] << 8);
    Parsed p;
    p.info.path = path;
    p.info.format = "VolVis .dat";
    p.spec.file = path;
    p.spec.sample = SampleType::UInt16;
    checkedVoxelCount(path, nx, ny, nz, 2);
    p.spec.dims = p.info.dims = glm::ivec3(nx, ny, nz);
    DataPiece piece;
    piece.path = path;
    piece.fileOffset = 6;
    p.spec.pieces.push_back(piece);
    distributeBytes(p.spec);
    requireExactSize(p.spec, "a VolVis .dat of " + describe(p.spec.dims, SampleType::UInt16));
    validateSpec(p.spec);
    p.info.notes.push_back("VolVis .dat: spacing not stored; 1 mm assumed");
    fillTypeInfo(p);
    return p;
}

bool looksLikeVoreenDat(const std::string& path) {
    const std::string head = readHead(path, 4096);
    return head.find("ObjectFileName") != std::string::npos || head.find("Resolution:") != std::string::npos;
}

Parsed parseVoreenDat(const std::string& path, const LoadOptions&) {
    TextHeader h = readTextHeader(path, TextHeader::Style::Voreen);
    Parsed p;
    p.info.path = path;
    p.info.format = "Voreen .dat";
    p.spec.file = path;
    const auto obj = h.get("objectfilename");
    if (!obj || obj->empty()) fail(path, "Voreen .dat lacks ObjectFileName");
    const auto res = h.get("resolution");
    if (!res) fail(path, "Voreen .dat lacks Resolution");
    const auto r = parseNumbers(path, "Resolution", *res, 3);
    for (double v : r)
        if (v != std::floor(v) || v < 1 || v > 2147483647.0) fail(path, "Resolution '" + *res + "' must be 3 positive integers");
    const glm::ivec3 dims(static_cast<int>(r[0]), static_cast<int>(r[1]), static_cast<int>(r[2]));
    glm::dvec3 spacing(1.0);
    if (auto st = h.get("slicethickness")) {
        const auto s = parseNumbers(path, "SliceThickness", *st, 3);
        spacing = glm::dvec3(s[0], s[1], s[2]);
    }
    checkSpacing(path, spacing, "SliceThickness");
    const auto fmt = h.get("format");
    if (!fmt) fail(path, "Voreen .dat lacks Format");
    const std::string f = lower(trim(*fmt));
    SampleType t;
    if (f == "uchar") t = SampleType::UInt8;
    else if (f == "char") t = SampleType::Int8;
    else if (f == "ushort" || f == "ushort_12") t = SampleType::UInt16;
    else if (f == "short") t = SampleType::Int16;
    else if (f == "uint") t = SampleType::UInt32;
    else if (f == "int") t = SampleType::Int32;
    else if (f == "float") t = SampleType::Float32;
    else if (f == "double") t = SampleType::Float64;
    else fail(path, "Voreen Format '" + *fmt + "' is not supported");
    if (auto om = h.get("objectmodel"); om && lower(*om) != "i" && lower(*om) != "l")
        fail(path, "Voreen ObjectModel '" + *om + "' is not supported (intensity volumes only)");
    if (auto m = h.get("modality"); m && lower(*m) != "unknown") p.info.modality = *m;
    if (auto e = h.get("endianness"); e && lower(*e) == "big") p.spec.bigEndian = true;
    p.spec.sample = t;
    checkedVoxelCount(path, dims.x, dims.y, dims.z, sampleSize(t));
    p.spec.dims = p.info.dims = dims;
    p.info.spacing = spacing;
    DataPiece piece;
    piece.path = joinPath(parentDir(path), *obj);
    p.spec.pieces.push_back(piece);
    distributeBytes(p.spec);
    regularFileSize(path, piece.path);
    requireExactSize(p.spec, describe(dims, t));
    validateSpec(p.spec);
    fillTypeInfo(p);
    return p;
}

Parsed parseVoreenVvd(const std::string& path, const LoadOptions&) {
    const std::uint64_t size = regularFileSize(path, path);
    if (size > (64u << 20)) fail(path, "a .vvd header over 64 MiB is not plausible");
    const std::string text = readHead(path, static_cast<std::size_t>(size));
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
        fail(path, std::string("not valid XML: ") + (doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
    const auto* root = doc.FirstChildElement("VoreenData");
    if (!root) fail(path, "no <VoreenData> element");
    const auto* vols = root->FirstChildElement("Volumes");
    const auto* vol = vols ? vols->FirstChildElement("Volume") : nullptr;
    if (!vol) fail(path, "no <Volumes><Volume> element");
    Parsed p;
    p.info.path = path;
    p.info.format = "Voreen .vvd";
    p.spec.file = path;
    if (vol->NextSiblingElement("Volume")) p.info.notes.push_back("file lists several volumes; the first is loaded");
    const auto* raw = vol->FirstChildElement("RawData");
    if (!raw) fail(path, "no <RawData> element");
    const char* fn = raw->Attribute("filename");
    const char* fmt = raw->Attribute("format");
    if (!fn || !*fn) fail(path, "<RawData> has no filename");
    if (!fmt) fail(path, "<RawData> has no format");
    const auto t = sampleTypeFromName(fmt);
    if (!t || std::string(fmt).find('(') != std::string::npos)
        fail(path, std::string("RawData format '") + fmt + "' is not supported (scalar volumes only)");
    std::int64_t d[3];
    const char* names[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        const char* a = raw->Attribute(names[i]);
        const auto v = a ? parseInt(a) : std::nullopt;
        if (!v) fail(path, std::string("<RawData> attribute ") + names[i] + " is missing or not an integer");
        d[i] = *v;
    }
    p.spec.sample = *t;
    checkedVoxelCount(path, d[0], d[1], d[2], sampleSize(*t));
    p.spec.dims = p.info.dims = glm::ivec3(static_cast<int>(d[0]), static_cast<int>(d[1]), static_cast<int>(d[2]));
    glm::dvec3 spacing(1.0);
    bool haveSpacing = false;
    auto readVec = [&](const tinyxml2::XMLElement* item, const char* what) {
        const auto* v = item->FirstChildElement("value");
        if (!v) fail(path, std::string("MetaItem ") + what + " has no <value>");
        glm::dvec3 r;
        for (int i = 0; i < 3; ++i) {
            const char* a = v->Attribute(names[i]);
            const auto n = a ? parseDouble(a) : std::nullopt;
            if (!n) fail(path, std::string("MetaItem ") + what + " value " + names[i] + " is missing or not a number");
            r[i] = *n;
        }
        return r;
    };
    if (const auto* meta = vol->FirstChildElement("MetaData")) {
        for (const auto* it = meta->FirstChildElement("MetaItem"); it; it = it->NextSiblingElement("MetaItem")) {
            const char* name = it->Attribute("name");
            if (!name) continue;
            const std::string n = name;
            if (n == "Spacing") spacing = readVec(it, "Spacing"), haveSpacing = true;
            else if (n == "Offset") p.info.origin = readVec(it, "Offset");
            else if (n == "Modality") {
                const auto* v = it->FirstChildElement("value");
                const char* m = v ? v->GetText() : it->Attribute("value");
                if (m && lower(m) != "unknown") p.info.modality = m;
            }
        }
    }
    if (!haveSpacing) p.info.notes.push_back("no Spacing meta item; 1 mm assumed");
    checkSpacing(path, spacing);
    p.info.spacing = spacing;
    DataPiece piece;
    piece.path = joinPath(parentDir(path), fn);
    p.spec.pieces.push_back(piece);
    distributeBytes(p.spec);
    regularFileSize(path, piece.path);
    requireExactSize(p.spec, describe(p.spec.dims, *t));
    validateSpec(p.spec);
    fillTypeInfo(p);
    return p;
}

} // namespace halo::io
