// NIfTI-1 and NIfTI-2: .nii, .nii.gz, and the two-file .hdr/.img form, and its ancestor Analyze
// 7.5 (a .hdr/.img pair without NIfTI's magic). The fixed-size header is decoded here (both byte
// orders); orientation from sform, else qform (RAS -> LPS); Analyze has none that can be trusted.
// The header's fields are read through one table (kFields) that gives each field's offset and
// type in both versions, in the order of nifti1.h; the checks follow, one function a concern.
#include "io/IoCommon.h"

#include <cmath>
#include <cstring>

namespace halo::io {

namespace {

struct Bytes {
    const std::string& s;
    bool swap;
    template <class T> T at(std::size_t off) const {
        T v;
        unsigned char b[sizeof(T)];
        std::memcpy(b, s.data() + off, sizeof(T));
        if (swap) std::reverse(b, b + sizeof(T));
        std::memcpy(&v, b, sizeof(T));
        return v;
    }
};

std::optional<SampleType> niftiType(int code) {
    switch (code) {
    case 2: return SampleType::UInt8;
    case 4: return SampleType::Int16;
    case 8: return SampleType::Int32;
    case 16: return SampleType::Float32;
    case 64: return SampleType::Float64;
    case 256: return SampleType::Int8;
    case 512: return SampleType::UInt16;
    case 768: return SampleType::UInt32;
    case 1024: return SampleType::Int64;
    case 1280: return SampleType::UInt64;
    default: return std::nullopt;
    }
}

glm::dmat3 quaternionMatrix(double b, double c, double d, double qfac) {
    double a = 1.0 - (b * b + c * c + d * d);
    if (a < 1e-7) { // the spec's rule: renormalise (b,c,d), a = 0
        const double n = std::sqrt(b * b + c * c + d * d);
        if (n > 0) b /= n, c /= n, d /= n;
        a = 0;
    } else {
        a = std::sqrt(a);
    }
    // Rows of R as in the NIfTI-1 header documentation; glm is column-major.
    const double r[3][3] = {{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
                            {2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)},
                            {2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b}};
    glm::dmat3 m;
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) m[col][row] = r[row][col];
    m[2] *= qfac;
    return m;
}

const glm::dmat3 kRasToLps(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));

// The fields this reader uses, both versions' integers widened to int64 and reals to double.
struct NiftiHeader {
    int version = 1;  ///< 1 or 2
    bool swap = false, twoFile = false, analyze = false;
    std::int64_t dim[8]{}, intent = 0, datatype = 0, units = 0, qcode = 0, scode = 0;
    double pixdim[8]{}, voxOffset = 0, slope = 0, inter = 0, quat[3]{}, qoff[3]{}, srow[12]{};
};

enum class FieldType { U8, I16, I32, I64, F32, F64 };
/// Where a field lies in one version's header: byte offset and element type.
struct FieldPlace {
    std::size_t offset;
    FieldType type;
};
/// One field (or array of `count` elements, contiguous in both versions) and where it goes.
struct NiftiField {
    const char* name;
    FieldPlace v1, v2;
    int count;
    std::int64_t* (*integer)(NiftiHeader&);  ///< the destination of an integer field, or null
    double* (*real)(NiftiHeader&);           ///< of a real one
};

// In the order of nifti1.h; NIfTI-2 stores integers as 32 or 64 bits and reals as doubles.
using H = NiftiHeader;
const NiftiField kFields[] = {
    {"dim", {40, FieldType::I16}, {16, FieldType::I64}, 8, [](H& h) { return h.dim; }, nullptr},
    {"intent_code", {68, FieldType::I16}, {504, FieldType::I32}, 1, [](H& h) { return &h.intent; }, nullptr},
    {"datatype", {70, FieldType::I16}, {12, FieldType::I16}, 1, [](H& h) { return &h.datatype; }, nullptr},
    {"pixdim", {76, FieldType::F32}, {104, FieldType::F64}, 8, nullptr, [](H& h) { return h.pixdim; }},
    {"vox_offset", {108, FieldType::F32}, {168, FieldType::I64}, 1, nullptr, [](H& h) { return &h.voxOffset; }},
    {"scl_slope", {112, FieldType::F32}, {176, FieldType::F64}, 1, nullptr, [](H& h) { return &h.slope; }},
    {"scl_inter", {116, FieldType::F32}, {184, FieldType::F64}, 1, nullptr, [](H& h) { return &h.inter; }},
    {"xyzt_units", {123, FieldType::U8}, {500, FieldType::I32}, 1, [](H& h) { return &h.units; }, nullptr},
    {"qform_code", {252, FieldType::I16}, {344, FieldType::I32}, 1, [](H& h) { return &h.qcode; }, nullptr},
    {"sform_code", {254, FieldType::I16}, {348, FieldType::I32}, 1, [](H& h) { return &h.scode; }, nullptr},
    {"quatern_bcd", {256, FieldType::F32}, {352, FieldType::F64}, 3, nullptr, [](H& h) { return h.quat; }},
    {"qoffset_xyz", {268, FieldType::F32}, {376, FieldType::F64}, 3, nullptr, [](H& h) { return h.qoff; }},
    {"srow_xyz", {280, FieldType::F32}, {400, FieldType::F64}, 12, nullptr, [](H& h) { return h.srow; }},
};

std::size_t fieldSize(FieldType t) {
    switch (t) {
    case FieldType::U8: return 1;
    case FieldType::I16: return 2;
    case FieldType::I32: case FieldType::F32: return 4;
    default: return 8;
    }
}

/// One element as a double and as an integer (the integer of a real is not used).
std::pair<double, std::int64_t> fieldValue(const Bytes& b, FieldType t, std::size_t off) {
    switch (t) {
    case FieldType::U8: return {double(static_cast<unsigned char>(b.s[off])), static_cast<unsigned char>(b.s[off])};
    case FieldType::I16: { const auto v = b.at<std::int16_t>(off); return {double(v), v}; }
    case FieldType::I32: { const auto v = b.at<std::int32_t>(off); return {double(v), v}; }
    case FieldType::I64: { const auto v = b.at<std::int64_t>(off); return {double(v), v}; }
    case FieldType::F32: return {b.at<float>(off), 0};
    default: return {b.at<double>(off), 0};
    }
}

void readFields(const std::string& head, NiftiHeader& h) {
    const Bytes b{head, h.swap};
    for (const auto& f : kFields) {
        const FieldPlace& at = h.version == 1 ? f.v1 : f.v2;
        for (int i = 0; i < f.count; ++i) {
            const auto [real, integer] = fieldValue(b, at.type, at.offset + i * fieldSize(at.type));
            if (f.integer) f.integer(h)[i] = integer;
            else f.real(h)[i] = real;
        }
    }
}

/// The version and byte order from sizeof_hdr (348 or 540, either order), then the magic: one
/// file or a .hdr/.img pair; a NIfTI-1-sized .hdr without magic is Analyze 7.5.
NiftiHeader headerForm(const std::string& path, const std::string& head) {
    NiftiHeader h;
    std::int32_t sz;
    std::memcpy(&sz, head.data(), 4);
    const std::int32_t szSwapped = static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(sz)));
    if (sz == 348 || szSwapped == 348) h.version = 1, h.swap = sz != 348;
    else if (sz == 540 || szSwapped == 540) h.version = 2, h.swap = sz != 540;
    else fail(path, "not a NIfTI file (header size field is " + std::to_string(sz) + ")");
    if (h.version == 2 && head.size() < 540) fail(path, "file too short for a NIfTI-2 header");
    if (h.version == 1) {
        const std::string magic = head.substr(344, 4);
        if (magic == std::string("n+1\0", 4)) h.twoFile = false;
        else if (magic == std::string("ni1\0", 4)) h.twoFile = true;
        else if (endsWith(path, ".hdr") || endsWith(path, ".hdr.gz")) h.twoFile = h.analyze = true;
        else fail(path, "NIfTI-1 magic is missing (and the file is not an Analyze 7.5 .hdr)");
    } else {
        const std::string magic = head.substr(4, 8);
        if (magic == std::string("n+2\0\r\n\032\n", 8)) h.twoFile = false;
        else if (magic == std::string("ni2\0\r\n\032\n", 8)) h.twoFile = true;
        else fail(path, "NIfTI-2 magic is missing or damaged");
    }
    return h;
}

/// Dimensions (the first 3D volume of a 4D+ file), sample type and byte order, and scaling.
void setGrid(const std::string& path, const NiftiHeader& h, Parsed& p) {
    // dim[0] axes.
    const std::int64_t nd = h.dim[0];
    if (nd < 1 || nd > 7) fail(path, "dim[0] = " + std::to_string(nd) + " must be 1..7");
    std::int64_t n[3] = {1, 1, 1};
    for (int i = 0; i < 3 && i < nd; ++i) n[i] = h.dim[i + 1];
    // CIFTI (intents 3000-3099) and other matrices put their data on the 5th axis and keep the
    // first three at 1: not a volume.
    if (h.intent >= 3000 && h.intent < 3100)
        fail(path, "a CIFTI file (NIfTI intent " + std::to_string(h.intent) + "): a matrix of surface and grey-ordinate data, not a volume");
    if (nd >= 5 && n[0] == 1 && n[1] == 1 && n[2] == 1)
        fail(path, "holds no 3D volume (dimensions 1 x 1 x 1, its data on axis 5 and beyond): a matrix, not a volume");
    std::int64_t extra = 1;
    for (int i = 4; i <= nd; ++i) {
        if (h.dim[i] < 1) fail(path, "dim[" + std::to_string(i) + "] = " + std::to_string(h.dim[i]) + " must be >= 1");
        // (found by fuzz_nifti: the product overflowed before being clamped)
        const std::int64_t cap = std::int64_t(1) << 40;
        extra = h.dim[i] > cap / extra ? cap : std::min(cap, extra * h.dim[i]);
    }
    if (extra > 1) p.info.notes.push_back("file holds " + std::to_string(extra) + " volumes; the first is loaded");

    const auto st = niftiType(static_cast<int>(h.datatype));
    if (!st) fail(path, "NIfTI datatype " + std::to_string(h.datatype) + " is not supported (complex and RGB are not scalar)");
    p.spec.sample = *st;
    checkedVoxelCount(path, n[0], n[1], n[2], sampleSize(*st));
    p.spec.dims = glm::ivec3(static_cast<int>(n[0]), static_cast<int>(n[1]), static_cast<int>(n[2]));
    p.info.dims = p.spec.dims;
    p.spec.bigEndian = (std::endian::native == std::endian::big) != h.swap;

    // Scaling: slope 0 (or non-finite) means none.
    if (std::isfinite(h.slope) && h.slope != 0) {
        if (!std::isfinite(h.inter)) fail(path, "scl_inter is not finite");
        p.spec.slope = h.slope;
        p.spec.inter = h.inter;
    }
}

/// Spacing, direction and origin: from sform, else qform (RAS -> LPS), else pixdim alone.
void setGeometry(const std::string& path, const NiftiHeader& h, Parsed& p) {
    double unit = 1.0;  // units of space
    switch (h.units & 7) {
    case 1: unit = 1000.0; break;  // metres
    case 3: unit = 0.001; break;   // micrometres
    default: break;                // mm or unknown
    }
    const std::int64_t nd = h.dim[0];
    glm::dmat3 m(1.0);
    glm::dvec3 origin(0.0);
    glm::dvec3 spacing(1.0);
    if (h.scode > 0) {
        for (int c = 0; c < 3; ++c) m[c] = glm::dvec3(h.srow[c], h.srow[4 + c], h.srow[8 + c]) * unit;
        origin = glm::dvec3(h.srow[3], h.srow[7], h.srow[11]) * unit;
        glm::dvec3 len;
        p.info.direction = kRasToLps * normalizedAxes(path, m, &len);
        // Unused axes (2D images) may have a zero column: keep spacing from pixdim there.
        spacing = len;
        p.info.orientationKnown = true;
        p.info.notes.push_back("orientation from sform (code " + std::to_string(h.scode) + ")");
    } else {
        for (int i = 0; i < 3; ++i) {
            const double v = i < nd ? h.pixdim[i + 1] : 1.0;
            spacing[i] = (v == 0 && i >= nd) ? 1.0 : v * unit;
        }
        checkSpacing(path, spacing, "pixdim");
        if (h.qcode > 0) {
            for (double q : h.quat)
                if (!std::isfinite(q)) fail(path, "qform quaternion is not finite");
            const double qfac = h.pixdim[0] < 0 ? -1.0 : 1.0;
            p.info.direction = kRasToLps * normalizedAxes(path, quaternionMatrix(h.quat[0], h.quat[1], h.quat[2], qfac), nullptr);
            origin = glm::dvec3(h.qoff[0], h.qoff[1], h.qoff[2]) * unit;
            p.info.orientationKnown = true;
            p.info.notes.push_back("orientation from qform (code " + std::to_string(h.qcode) + ")");
        } else if (h.analyze) {
            // LAS, the radiological storage that SPM and FSL assume for Analyze: i to the left.
            p.info.direction = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
            p.info.notes.push_back("Analyze 7.5 carries no reliable orientation: axes taken as LAS (radiological, as SPM and "
                                   "FSL read it); set the orientation (--orient) if left and right are swapped");
        } else {
            p.info.direction = kRasToLps;
            p.info.notes.push_back("no qform or sform: axes taken as RAS");
        }
    }
    checkSpacing(path, spacing);
    p.info.spacing = spacing;
    p.info.origin = kRasToLps * origin;
}

/// The voxels: after vox_offset in the same file, or in the .img beside a two-file header.
void addPiece(const std::string& path, bool gz, const NiftiHeader& h, Parsed& p) {
    DataPiece piece;
    if (!std::isfinite(h.voxOffset) || h.voxOffset < 0 || h.voxOffset > 1e15)
        fail(path, "vox_offset " + std::to_string(h.voxOffset) + " is invalid");
    std::uint64_t off = static_cast<std::uint64_t>(h.voxOffset);
    if (h.twoFile) {
        std::string img = path;
        if (endsWith(img, ".hdr")) img = img.substr(0, img.size() - 4) + ".img";
        else if (endsWith(img, ".hdr.gz")) img = img.substr(0, img.size() - 7) + ".img.gz";
        else fail(path, "a two-file NIfTI header must be named .hdr");
        piece.path = img;
        piece.encoding = endsWith(img, ".gz") ? Encoding::Zlib : Encoding::Raw;
    } else {
        if (off < static_cast<std::uint64_t>(h.version == 1 ? 348 : 540))
            fail(path, "vox_offset " + std::to_string(off) + " lies inside the header");
        piece.path = path;
        piece.encoding = gz ? Encoding::Zlib : Encoding::Raw;
    }
    if (piece.encoding == Encoding::Zlib) piece.skip = off;
    else piece.fileOffset = off;
    p.spec.pieces.push_back(piece);
}

} // namespace

Parsed parseNifti(const std::string& path, const LoadOptions&) {
    const bool gz = endsWith(path, ".gz");
    const std::string head = gz ? readGzipHead(path, 544) : readHead(path, 544);
    if (head.size() < 348) fail(path, "file too short for a NIfTI header (" + std::to_string(head.size()) + " bytes)");
    Parsed p;
    p.info.path = path;
    p.spec.file = path;
    NiftiHeader h = headerForm(path, head);
    readFields(head, h);
    p.info.format = h.version == 1 ? "NIfTI-1" : "NIfTI-2";
    if (h.analyze) {
        // Analyze 7.5 has the same image dimensions and pixdim, but no qform/sform (those
        // bytes are its data history) and no intent; SPM keeps a scale factor in funused1
        // (the bytes of scl_slope) and 0 in scl_inter's.
        h.qcode = h.scode = 0;
        h.intent = 0;
        h.inter = 0;
        h.units = 2;
        p.info.format = "Analyze 7.5";
    }
    p.info.format += gz ? " (gzip)" : "";
    setGrid(path, h, p);
    setGeometry(path, h, p);
    addPiece(path, gz, h, p);
    distributeBytes(p.spec);
    validateSpec(p.spec);
    fillTypeInfo(p);
    return p;
}

} // namespace halo::io
