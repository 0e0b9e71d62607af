// MetaImage (ITK/VTK): .mha with LOCAL data, .mhd + data file(s); raw or zlib-compressed.
// The header's keys are read in the order of ITK's MetaImage documentation: the grid, then the
// geometry, then where the data are.
#include "io/IoCommon.h"
#include "io/TextHeader.h"

#include <cmath>

namespace halo::io {

namespace {
std::optional<SampleType> metType(const std::string& t) {
    static const std::pair<const char*, SampleType> names[] = {
        {"met_uchar", SampleType::UInt8},   {"met_char", SampleType::Int8},
        {"met_ushort", SampleType::UInt16}, {"met_short", SampleType::Int16},
        {"met_uint", SampleType::UInt32},   {"met_int", SampleType::Int32},
        {"met_ulong", SampleType::UInt32},  {"met_long", SampleType::Int32},
        {"met_ulong_long", SampleType::UInt64}, {"met_long_long", SampleType::Int64},
        {"met_float", SampleType::Float32}, {"met_double", SampleType::Float64},
    };
    const std::string l = lower(trim(t));
    for (const auto& [n, s] : names)
        if (l == n) return s;
    return std::nullopt;
}

bool truthy(const std::string& v) {
    const std::string l = lower(trim(v));
    return l == "true" || l == "1" || l == "yes";
}
} // namespace

namespace {

/// NDims, DimSize and ElementType: the grid (the first volume of a 4D image). Returns NDims.
int readGrid(const std::string& path, const TextHeader& h, Parsed& p) {
    if (auto ot = h.get("objecttype"); ot && lower(*ot) != "image")
        fail(path, "MetaImage ObjectType '" + *ot + "' is not Image");
    const auto ndS = h.get("ndims");
    if (!ndS) fail(path, "MetaImage header lacks NDims");
    const auto nd = parseInt(*ndS);
    if (!nd || *nd < 1 || *nd > 4) fail(path, "NDims '" + *ndS + "' must be 1..4");
    const int n = static_cast<int>(*nd);

    const auto dsS = h.get("dimsize");
    if (!dsS) fail(path, "MetaImage header lacks DimSize");
    const auto dw = splitWords(*dsS);
    if (static_cast<int>(dw.size()) != n) fail(path, "DimSize '" + *dsS + "' needs " + std::to_string(n) + " sizes");
    std::int64_t d[4] = {1, 1, 1, 1};
    for (int i = 0; i < n; ++i) {
        const auto v = parseInt(dw[i]);
        if (!v || *v < 1) fail(path, "DimSize entry '" + dw[i] + "' must be a positive integer");
        d[i] = *v;
    }
    if (n == 4 && d[3] != 1) p.info.notes.push_back("4D image: the first volume is loaded");

    const auto etS = h.get("elementtype");
    if (!etS) fail(path, "MetaImage header lacks ElementType");
    const auto st = metType(*etS);
    if (!st) fail(path, "unsupported ElementType '" + *etS + "'");
    p.spec.sample = *st;
    if (auto ch = h.get("elementnumberofchannels"); ch && trim(*ch) != "1")
        fail(path, "ElementNumberOfChannels " + *ch + " is not supported (scalar images only)");
    checkedVoxelCount(path, d[0], d[1], d[2], sampleSize(*st));
    p.spec.dims = glm::ivec3(static_cast<int>(d[0]), static_cast<int>(d[1]), static_cast<int>(d[2]));
    p.info.dims = p.spec.dims;
    return n;
}

/// Spacing, direction, origin and modality of an image of n dimensions.
void readGeometry(const std::string& path, const TextHeader& h, int n, Parsed& p) {
    auto vec = [&](const std::string& key) -> std::optional<glm::dvec3> {
        const auto v = h.get(key);
        if (!v) return std::nullopt;
        const auto nums = parseNumbers(path, key, *v, static_cast<std::size_t>(std::min(n, 3)));
        glm::dvec3 r(1.0);
        for (int i = 0; i < std::min(n, 3); ++i) r[i] = nums[i];
        return r;
    };
    glm::dvec3 spacing(1.0);
    if (auto s = vec("elementspacing")) spacing = *s;
    else if (auto s2 = vec("elementsize")) spacing = *s2;
    else p.info.notes.push_back("no ElementSpacing; 1 mm assumed");
    checkSpacing(path, spacing, "ElementSpacing");
    p.info.spacing = spacing;

    // Direction: rows of TransformMatrix (or Rotation/Orientation) are the axes' directions.
    // Without one the identity (LPS, ITK's default) is assumed and the orientation is unknown.
    for (const char* key : {"transformmatrix", "rotation", "orientation"}) {
        const auto v = h.get(key);
        if (!v) continue;
        if (n != 3) break;
        const auto m = parseNumbers(path, key, *v, 9);
        glm::dmat3 dir;
        for (int axis = 0; axis < 3; ++axis) dir[axis] = glm::dvec3(m[3 * axis], m[3 * axis + 1], m[3 * axis + 2]);
        p.info.direction = normalizedAxes(path, dir, nullptr);
        p.info.orientationKnown = true;
        break;
    }
    for (const char* key : {"offset", "position", "origin"})
        if (h.get(key)) {
            if (n == 3) p.info.origin = *vec(key);
            break;
        }
    if (auto mod = h.get("modality")) {
        std::string m = trim(*mod);
        if (m.rfind("MET_MOD_", 0) == 0) m = m.substr(8);
        if (m != "UNKNOWN") p.info.modality = m;
    }
}

/// Byte order, compression, header size and ElementDataFile: the data pieces.
void readData(const std::string& path, const TextHeader& h, Parsed& p) {
    bool msb = false;
    if (auto v = h.get("elementbyteordermsb")) msb = truthy(*v);
    else if (auto v2 = h.get("binarydatabyteordermsb")) msb = truthy(*v2);
    p.spec.bigEndian = msb;
    if (auto bd = h.get("binarydata"); bd && !truthy(*bd)) fail(path, "ASCII MetaImage data (BinaryData = False) is not supported");

    const bool compressed = h.get("compresseddata") && truthy(*h.get("compresseddata"));
    std::uint64_t compressedSize = 0;
    if (auto cs = h.get("compresseddatasize")) {
        const auto v = parseInt(*cs);
        if (!v || *v < 1) fail(path, "CompressedDataSize '" + *cs + "' must be a positive integer");
        compressedSize = static_cast<std::uint64_t>(*v);
    }
    std::int64_t headerSize = 0;
    if (auto hs = h.get("headersize")) {
        const auto v = parseInt(*hs);
        if (!v || *v < -1) fail(path, "HeaderSize '" + *hs + "' must be -1 or a non-negative integer");
        headerSize = *v;
        if (headerSize == -1 && compressed) fail(path, "HeaderSize -1 needs uncompressed data");
    }
    const auto dfS = h.get("elementdatafile");
    if (!dfS) fail(path, "MetaImage header lacks ElementDataFile");
    const std::string df = trim(*dfS);
    const std::string dir = parentDir(path);
    std::vector<std::string> files;
    bool local = false;
    const auto dfw = splitWords(df);
    if (lower(df) == "local") {
        local = true;
        files.push_back(path);
    } else if (!dfw.empty() && dfw[0] == "LIST") {
        for (const auto& l : h.trailing)
            if (!trim(l).empty()) files.push_back(joinPath(dir, trim(l)));
        if (files.empty()) fail(path, "ElementDataFile = LIST is followed by no file names");
    } else if (dfw.size() >= 4 && dfw[0].find('%') != std::string::npos) {
        fail(path, "ElementDataFile patterns are not supported; use LIST");
    } else {
        files.push_back(joinPath(dir, df));
    }
    p.info.format += local ? " (.mha, local data" : " (detached data";
    p.info.format += compressed ? ", zlib)" : ")";
    if (compressed && files.size() > 1) fail(path, "compressed data split over several files is not supported");
    for (const auto& f : files) {
        DataPiece piece;
        piece.path = f;
        piece.encoding = compressed ? Encoding::Zlib : Encoding::Raw;
        piece.fileOffset = local ? h.dataOffset : 0;
        if (headerSize == -1) piece.fromEnd = true;
        else piece.fileOffset += static_cast<std::uint64_t>(headerSize);
        piece.encodedBytes = compressedSize;
        p.spec.pieces.push_back(piece);
    }
}

} // namespace

Parsed parseMetaImage(const std::string& path, const LoadOptions&) {
    const TextHeader h = readTextHeader(path, TextHeader::Style::Meta);
    Parsed p;
    p.info.path = path;
    p.info.format = "MetaImage";
    p.spec.file = path;
    const int n = readGrid(path, h, p);
    readGeometry(path, h, n, p);
    readData(path, h, p);
    distributeBytes(p.spec);
    validateSpec(p.spec);
    fillTypeInfo(p);
    return p;
}

} // namespace halo::io
