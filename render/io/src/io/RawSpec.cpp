// Checking a header's description of the data (dimensions, spacing, pieces, sizes), loading the data it describes, and the geometry of its axes.
#include "io/IoCommon.h"
#include "io/SampleAccess.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

namespace halo::io {

// ---- checks ---------------------------------------------------------------------------------
namespace {
std::string big(unsigned __int128 v) {
    if (v == 0) return "0";
    std::string s;
    while (v) s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(v % 10))), v /= 10;
    return s;
}
std::string approx(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", v);
    return b;
}
} // namespace

std::uint64_t checkedVoxelCount(const std::string& file, std::int64_t nx, std::int64_t ny,
                                std::int64_t nz, std::size_t bytesPerVoxel) {
    const std::string d = std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
    const std::int64_t maxDim = std::numeric_limits<int>::max();
    if (nx < 1 || ny < 1 || nz < 1 || nx > maxDim || ny > maxDim || nz > maxDim)
        fail(file, "dimensions " + d + " must each be between 1 and " + std::to_string(maxDim));
    const unsigned __int128 n = static_cast<unsigned __int128>(nx) * static_cast<unsigned __int128>(ny) *
                                static_cast<unsigned __int128>(nz);
    if (n * bytesPerVoxel > (static_cast<unsigned __int128>(1) << 60))
        fail(file, "dimensions " + d + " claim " + approx(static_cast<double>(n * bytesPerVoxel) / 1e12) +
                       " TB of voxels, more than any file can hold");
    return static_cast<std::uint64_t>(n);
}

void checkSpacing(const std::string& file, glm::dvec3 s, const char* what) {
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(s[a]) || s[a] <= 0)
            fail(file, std::string(what) + " must be finite and positive (axis " +
                           std::to_string(a) + " is " + std::to_string(s[a]) + ")");
}

std::size_t voxelBytes(const RawSpec& spec) { return sampleSize(spec.sample) * std::size_t(spec.components); }

void distributeBytes(RawSpec& spec) {
    const std::uint64_t total = checkedVoxelCount(spec.file, spec.dims.x, spec.dims.y, spec.dims.z,
                                                  voxelBytes(spec)) *
                                voxelBytes(spec);
    const std::uint64_t n = spec.pieces.size();
    if (n == 0) fail(spec.file, "no data file");
    if (total % n != 0)
        fail(spec.file, std::to_string(n) + " data files cannot evenly hold " +
                            std::to_string(total) + " bytes of voxels");
    for (auto& p : spec.pieces) p.bytes = total / n;
}

void validateSpec(RawSpec& spec) {
    const std::uint64_t total = checkedVoxelCount(spec.file, spec.dims.x, spec.dims.y, spec.dims.z,
                                                  voxelBytes(spec)) *
                                voxelBytes(spec);
    std::uint64_t sum = 0;
    for (auto& p : spec.pieces) {
        const std::uint64_t size = regularFileSize(spec.file, p.path);
        const std::string which = p.path == spec.file ? std::string("the file") : "'" + p.path + "'";
        if (p.encoding == Encoding::Raw) {
            if (p.fromEnd) {
                if (p.bytes > size)
                    fail(spec.file, which + " holds " + std::to_string(size) + " bytes but the header needs " +
                                        std::to_string(p.bytes));
                p.fileOffset = size - p.bytes;
                p.skip = 0;
                p.fromEnd = false;
            }
            const unsigned __int128 need = static_cast<unsigned __int128>(p.fileOffset) + p.skip + p.bytes;
            if (need > size)
                fail(spec.file, which + " holds " + std::to_string(size) + " bytes but the header needs " +
                                    big(need) + " (" +
                                    std::to_string(p.fileOffset + p.skip) + " before the voxels + " +
                                    std::to_string(p.bytes) + " voxel bytes)");
        } else {
            if (p.fromEnd) fail(spec.file, "data at the end of the file needs raw encoding");
            if (p.fileOffset >= size)
                fail(spec.file, which + " ends before its compressed data (" + std::to_string(size) + " bytes)");
            std::uint64_t avail = size - p.fileOffset;
            if (p.encodedBytes && p.encodedBytes < avail) avail = p.encodedBytes;
            // Deflate cannot expand more than about 1032:1.
            const unsigned __int128 need = static_cast<unsigned __int128>(p.skip) + p.bytes;
            if (need > static_cast<unsigned __int128>(avail) * 1100 + 4096)
                fail(spec.file, "compressed data of " + std::to_string(avail) + " bytes in " + which +
                                    " cannot hold the " + big(need) +
                                    " bytes the header claims");
        }
        sum += p.bytes;
    }
    if (sum != total)
        fail(spec.file, "data pieces hold " + std::to_string(sum) + " bytes, volume needs " + std::to_string(total));
}

void reportProgress(const LoadOptions& o, double fraction) {
    if (o.progress && !o.progress(std::clamp(fraction, 0.0, 1.0))) throw Cancelled();
}

// ---- loading a spec -------------------------------------------------------------------------
namespace {
constexpr bool kHostBig = std::endian::native == std::endian::big;

std::size_t sliceBytes(const RawSpec& s, std::size_t maxBytes) {
    const std::uint64_t b = static_cast<std::uint64_t>(s.dims.x) * s.dims.y * voxelBytes(s);
    if (b > maxBytes) fail(s.file, "one slice needs " + std::to_string(b) + " bytes, more than the limit");
    return static_cast<std::size_t>(b);
}

std::pair<double, double> scanRange(const RawSpec& s, const LoadOptions& o) {
    PieceReader r(s);
    std::vector<std::uint8_t> buf(sliceBytes(s, o.maxBytes));
    const bool swap = s.bigEndian != kHostBig;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const std::size_t n = static_cast<std::size_t>(s.dims.x) * s.dims.y;
    for (int z = 0; z < s.dims.z; ++z) {
        r.read(buf.data(), buf.size());
        withSampleType(s.sample, [&](auto st) {
            using T = decltype(st);
            for (std::size_t i = 0; i < n; ++i) {
                const double v = static_cast<double>(loadAs<T>(buf.data() + i * sizeof(T), swap));
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        });
        reportProgress(o, 0.5 * (z + 1) / s.dims.z);
    }
    if (!(lo <= hi)) lo = hi = 0;
    return {lo, hi};
}
} // namespace

void fillTypeInfo(Parsed& p) {
    if (p.spec.components > 1) {
        if (p.spec.sample != SampleType::UInt8 && p.spec.sample != SampleType::UInt16)
            fail(p.spec.file, std::string("colour samples of type ") + sampleTypeName(p.spec.sample) +
                                  " are not supported (8- or 16-bit unsigned components)");
        p.info.color = true;
        p.info.type = VoxelType::UInt8;
        p.info.sourceType = std::string(sampleTypeName(p.spec.sample)) + (p.spec.components == 4 ? " RGBA" : " RGB");
        if (sampleSize(p.spec.sample) > 1) p.info.sourceType += p.spec.bigEndian ? " big-endian" : " little-endian";
        return;
    }
    const auto t = chooseVoxelType(p.spec.sample, p.spec.slope, p.spec.inter, std::nullopt);
    p.info.type = t.value_or(VoxelType::Float32);
    p.info.sourceType = sampleTypeName(p.spec.sample);
    if (sampleSize(p.spec.sample) > 1) p.info.sourceType += p.spec.bigEndian ? " big-endian" : " little-endian";
    p.info.rescaleSlope = p.spec.slope;
    p.info.rescaleIntercept = p.spec.inter;
    if (!t) p.info.notes.push_back(std::string(sampleTypeName(p.spec.sample)) +
                                   " samples: the loaded type is chosen from the value range when loading");
}

Volume loadSpec(Parsed& p, const LoadOptions& o) {
    RawSpec& s = p.spec;
    const bool color = s.components > 1;  // colour volumes load as uint8 (fillTypeInfo)
    auto t = color ? std::optional<VoxelType>(VoxelType::UInt8) : chooseVoxelType(s.sample, s.slope, s.inter, std::nullopt);
    double p0 = 0;
    if (!t) {
        const auto range = scanRange(s, o);
        t = chooseVoxelType(s.sample, s.slope, s.inter, range).value_or(VoxelType::Float32);
        p0 = 0.5;
        const double big = std::max(std::abs(range.first * s.slope + s.inter), std::abs(range.second * s.slope + s.inter));
        if (*t == VoxelType::Float32 && big > 16777216.0)
            p.info.notes.push_back("values up to " + std::to_string(big) +
                                   " stored as float32 (integers beyond 2^24 are rounded)");
        // Replace the "chosen when loading" note with the outcome.
        std::erase_if(p.info.notes, [](const std::string& n) { return n.find("chosen from the value range") != std::string::npos; });
        p.info.notes.push_back(std::string(sampleTypeName(s.sample)) + " samples (" +
                               std::to_string(range.first) + ".." + std::to_string(range.second) +
                               ") loaded as " + voxelTypeName(*t));
    } else if (isIntegerSample(s.sample) && sampleSize(s.sample) > 2) {
        // unreachable today (identity 32-bit ints always need the range) but keeps notes honest
    }
    p.info.type = *t;
    p.info.downsample = o.downsample;
    VolumeBuilder b(s.file, s.dims, *t, p.info.spacing, o, p0, 1.0);
    PieceReader r(s);
    std::vector<std::uint8_t> buf(sliceBytes(s, o.maxBytes));
    const bool swap = s.bigEndian != kHostBig && sampleSize(s.sample) > 1;
    for (int z = 0; z < s.dims.z; ++z) {
        r.read(buf.data(), buf.size());
        if (color) b.addColorSlice(buf.data(), s.sample, swap, s.components);
        else b.addSlice(buf.data(), s.sample, swap, s.slope, s.inter);
    }
    Volume v = b.finish();
    v.setDirection(p.info.direction);
    v.modality = p.info.modality;
    v.source = p.info.path;
    return v;
}

// ---- geometry -------------------------------------------------------------------------------
glm::dmat3 normalizedAxes(const std::string& file, const glm::dmat3& m, glm::dvec3* lengths) {
    glm::dmat3 d(1.0);
    for (int c = 0; c < 3; ++c) {
        const glm::dvec3 v = m[c];
        const double len = glm::length(v);
        if (!std::isfinite(len) || len <= 0)
            fail(file, "direction of axis " + std::to_string(c) + " is zero or not finite");
        d[c] = v / len;
        if (lengths) (*lengths)[c] = len;
    }
    if (std::abs(glm::determinant(d)) < 1e-3) fail(file, "the axis directions are parallel (degenerate)");
    return d;
}

} // namespace halo::io
