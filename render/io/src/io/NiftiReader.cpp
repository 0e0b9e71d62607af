// NIfTI-1 and NIfTI-2: .nii, .nii.gz, and the two-file .hdr/.img form, and its ancestor Analyze
// 7.5 (a .hdr/.img pair without NIfTI's magic). The fixed-size header is decoded here (both byte
// orders); orientation from sform, else qform (RAS -> LPS); Analyze has none that can be trusted.
// Length: parseNifti checks the NIfTI-1/2 header field by field in the order of nifti1.h; split up,
// the checks would be scattered over functions that share all of the header's state.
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

} // namespace

Parsed parseNifti(const std::string& path, const LoadOptions&) {
    const bool gz = endsWith(path, ".gz");
    const std::string head = gz ? readGzipHead(path, 544) : readHead(path, 544);
    if (head.size() < 348) fail(path, "file too short for a NIfTI header (" + std::to_string(head.size()) + " bytes)");

    Parsed p;
    p.info.path = path;
    p.spec.file = path;
    std::int32_t sz;
    std::memcpy(&sz, head.data(), 4);
    const std::int32_t szSwapped = static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(sz)));
    int version = 0;
    bool swap = false;
    if (sz == 348 || szSwapped == 348) version = 1, swap = sz != 348;
    else if (sz == 540 || szSwapped == 540) version = 2, swap = sz != 540;
    else fail(path, "not a NIfTI file (header size field is " + std::to_string(sz) + ")");
    if (version == 2 && head.size() < 540) fail(path, "file too short for a NIfTI-2 header");
    const Bytes b{head, swap};

    std::int64_t dim[8];
    double pixdim[8];
    int datatype, qcode, scode, units;
    double slope, inter, voxOffset, quat[3], qoff[3], srow[3][4];
    bool twoFile = false, analyze = false;
    int intent = 0;
    if (version == 1) {
        const std::string magic = head.substr(344, 4);
        if (magic == std::string("n+1\0", 4)) twoFile = false;
        else if (magic == std::string("ni1\0", 4)) twoFile = true;
        else if (endsWith(path, ".hdr") || endsWith(path, ".hdr.gz")) twoFile = analyze = true;
        else fail(path, "NIfTI-1 magic is missing (and the file is not an Analyze 7.5 .hdr)");
        intent = b.at<std::int16_t>(68);
        for (int i = 0; i < 8; ++i) dim[i] = b.at<std::int16_t>(40 + 2 * i);
        datatype = b.at<std::int16_t>(70);
        for (int i = 0; i < 8; ++i) pixdim[i] = b.at<float>(76 + 4 * i);
        voxOffset = b.at<float>(108);
        slope = b.at<float>(112);
        inter = b.at<float>(116);
        units = static_cast<unsigned char>(head[123]);
        qcode = b.at<std::int16_t>(252);
        scode = b.at<std::int16_t>(254);
        for (int i = 0; i < 3; ++i) quat[i] = b.at<float>(256 + 4 * i), qoff[i] = b.at<float>(268 + 4 * i);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) srow[r][c] = b.at<float>(280 + 16 * r + 4 * c);
        p.info.format = "NIfTI-1";
        if (analyze) {
            // Analyze 7.5 has the same image dimensions and pixdim, but no qform/sform (those
            // bytes are its data history) and no intent; SPM keeps a scale factor in funused1
            // (the bytes of scl_slope) and 0 in scl_inter's.
            qcode = scode = 0;
            intent = 0;
            inter = 0;
            units = 2;
            p.info.format = "Analyze 7.5";
        }
    } else {
        const std::string magic = head.substr(4, 8);
        if (magic == std::string("n+2\0\r\n\032\n", 8)) twoFile = false;
        else if (magic == std::string("ni2\0\r\n\032\n", 8)) twoFile = true;
        else fail(path, "NIfTI-2 magic is missing or damaged");
        datatype = b.at<std::int16_t>(12);
        for (int i = 0; i < 8; ++i) dim[i] = b.at<std::int64_t>(16 + 8 * i);
        for (int i = 0; i < 8; ++i) pixdim[i] = b.at<double>(104 + 8 * i);
        const std::int64_t vo = b.at<std::int64_t>(168);
        voxOffset = static_cast<double>(vo);
        slope = b.at<double>(176);
        inter = b.at<double>(184);
        qcode = b.at<std::int32_t>(344);
        scode = b.at<std::int32_t>(348);
        for (int i = 0; i < 3; ++i) quat[i] = b.at<double>(352 + 8 * i), qoff[i] = b.at<double>(376 + 8 * i);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) srow[r][c] = b.at<double>(400 + 32 * r + 8 * c);
        units = b.at<std::int32_t>(500);
        intent = b.at<std::int32_t>(504);
        p.info.format = "NIfTI-2";
    }
    p.info.format += gz ? " (gzip)" : "";

    // Dimensions: dim[0] axes; take the first 3D volume of a 4D+ file.
    const std::int64_t nd = dim[0];
    if (nd < 1 || nd > 7) fail(path, "dim[0] = " + std::to_string(nd) + " must be 1..7");
    std::int64_t n[3] = {1, 1, 1};
    for (int i = 0; i < 3 && i < nd; ++i) n[i] = dim[i + 1];
    // CIFTI (intents 3000-3099) and other matrices put their data on the 5th axis and keep the
    // first three at 1: not a volume.
    if (intent >= 3000 && intent < 3100)
        fail(path, "a CIFTI file (NIfTI intent " + std::to_string(intent) + "): a matrix of surface and grey-ordinate data, not a volume");
    if (nd >= 5 && n[0] == 1 && n[1] == 1 && n[2] == 1)
        fail(path, "holds no 3D volume (dimensions 1 x 1 x 1, its data on axis 5 and beyond): a matrix, not a volume");
    std::int64_t extra = 1;
    for (int i = 4; i <= nd; ++i) {
        if (dim[i] < 1) fail(path, "dim[" + std::to_string(i) + "] = " + std::to_string(dim[i]) + " must be >= 1");
        // (found by fuzz_nifti: the product overflowed before being clamped)
        const std::int64_t cap = std::int64_t(1) << 40;
        extra = dim[i] > cap / extra ? cap : std::min(cap, extra * dim[i]);
    }
    if (extra > 1) p.info.notes.push_back("file holds " + std::to_string(extra) + " volumes; the first is loaded");

    const auto st = niftiType(datatype);
    if (!st) fail(path, "NIfTI datatype " + std::to_string(datatype) + " is not supported (complex and RGB are not scalar)");
    p.spec.sample = *st;
    checkedVoxelCount(path, n[0], n[1], n[2], sampleSize(*st));
    p.spec.dims = glm::ivec3(static_cast<int>(n[0]), static_cast<int>(n[1]), static_cast<int>(n[2]));
    p.info.dims = p.spec.dims;
    p.spec.bigEndian = (std::endian::native == std::endian::big) != swap;

    // Scaling: slope 0 (or non-finite) means none.
    if (std::isfinite(slope) && slope != 0) {
        if (!std::isfinite(inter)) fail(path, "scl_inter is not finite");
        p.spec.slope = slope;
        p.spec.inter = inter;
    }

    // Units of space.
    double unit = 1.0;
    switch (units & 7) {
    case 1: unit = 1000.0; break;  // metres
    case 3: unit = 0.001; break;   // micrometres
    default: break;                // mm or unknown
    }

    // Geometry.
    glm::dmat3 m(1.0);
    glm::dvec3 origin(0.0);
    glm::dvec3 spacing(1.0);
    if (scode > 0) {
        for (int c = 0; c < 3; ++c)
            m[c] = glm::dvec3(srow[0][c], srow[1][c], srow[2][c]) * unit;
        origin = glm::dvec3(srow[0][3], srow[1][3], srow[2][3]) * unit;
        glm::dvec3 len;
        p.info.direction = kRasToLps * normalizedAxes(path, m, &len);
        // Unused axes (2D images) may have a zero column: keep spacing from pixdim there.
        spacing = len;
        p.info.orientationKnown = true;
        p.info.notes.push_back("orientation from sform (code " + std::to_string(scode) + ")");
    } else {
        for (int i = 0; i < 3; ++i) {
            const double v = i < nd ? pixdim[i + 1] : 1.0;
            spacing[i] = (v == 0 && i >= nd) ? 1.0 : v * unit;
        }
        checkSpacing(path, spacing, "pixdim");
        if (qcode > 0) {
            for (double q : quat)
                if (!std::isfinite(q)) fail(path, "qform quaternion is not finite");
            const double qfac = pixdim[0] < 0 ? -1.0 : 1.0;
            p.info.direction = kRasToLps * normalizedAxes(path, quaternionMatrix(quat[0], quat[1], quat[2], qfac), nullptr);
            origin = glm::dvec3(qoff[0], qoff[1], qoff[2]) * unit;
            p.info.orientationKnown = true;
            p.info.notes.push_back("orientation from qform (code " + std::to_string(qcode) + ")");
        } else if (analyze) {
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

    // Data.
    DataPiece piece;
    if (!std::isfinite(voxOffset) || voxOffset < 0 || voxOffset > 1e15)
        fail(path, "vox_offset " + std::to_string(voxOffset) + " is invalid");
    std::uint64_t off = static_cast<std::uint64_t>(voxOffset);
    if (twoFile) {
        std::string img = path;
        if (endsWith(img, ".hdr")) img = img.substr(0, img.size() - 4) + ".img";
        else if (endsWith(img, ".hdr.gz")) img = img.substr(0, img.size() - 7) + ".img.gz";
        else fail(path, "a two-file NIfTI header must be named .hdr");
        piece.path = img;
        piece.encoding = endsWith(img, ".gz") ? Encoding::Zlib : Encoding::Raw;
    } else {
        if (off < static_cast<std::uint64_t>(version == 1 ? 348 : 540))
            fail(path, "vox_offset " + std::to_string(off) + " lies inside the header");
        piece.path = path;
        piece.encoding = gz ? Encoding::Zlib : Encoding::Raw;
    }
    if (piece.encoding == Encoding::Zlib) piece.skip = off;
    else piece.fileOffset = off;
    p.spec.pieces.push_back(piece);
    distributeBytes(p.spec);
    validateSpec(p.spec);
    fillTypeInfo(p);
    return p;
}

} // namespace halo::io
