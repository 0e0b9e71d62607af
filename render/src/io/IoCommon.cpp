#include "io/IoCommon.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include <sys/stat.h>

namespace fs = std::filesystem;

namespace halo::io {

void fail(const std::string& file, const std::string& problem) {
    throw InputError(file + ": " + problem);
}

// ---- text -----------------------------------------------------------------------------------
std::string trim(std::string_view s) {
    std::size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return std::string(s.substr(a, b - a));
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::vector<std::string> splitWords(std::string_view s) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        std::size_t j = i;
        while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
        if (j > i) out.emplace_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

bool endsWith(std::string_view s, std::string_view suffix) {
    if (suffix.size() > s.size()) return false;
    for (std::size_t i = 0; i < suffix.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) !=
            std::tolower(static_cast<unsigned char>(suffix[i])))
            return false;
    return true;
}

std::optional<double> parseDouble(std::string_view sv) {
    const std::string s = trim(sv);
    if (s.empty() || s.size() > 64) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) return std::nullopt;
    return v;
}

std::optional<std::int64_t> parseInt(std::string_view sv) {
    std::string s = trim(sv);
    if (!s.empty() && s[0] == '+') s.erase(0, 1);
    std::int64_t v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
    return v;
}

std::vector<double> parseNumbers(const std::string& file, const std::string& what,
                                 std::string_view s, std::size_t n) {
    const auto words = splitWords(s);
    if (words.size() < n)
        fail(file, what + " needs " + std::to_string(n) + " numbers (got '" + trim(s) + "')");
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) {
        auto v = parseDouble(words[i]);
        if (!v) fail(file, what + ": '" + words[i] + "' is not a number");
        out.push_back(*v);
    }
    return out;
}

// ---- files ----------------------------------------------------------------------------------
std::string parentDir(const std::string& path) {
    const fs::path p(path);
    return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

std::string joinPath(const std::string& dir, const std::string& name) {
    const fs::path n(name);
    if (n.is_absolute()) return name;
    return (fs::path(dir) / n).string();
}

std::uint64_t regularFileSize(const std::string& file, const std::string& path) {
    std::error_code ec;
    const auto st = fs::status(path, ec);
    const bool self = file == path;
    if (ec || !fs::exists(st))
        fail(file, self ? std::string("file not found") : "data file '" + path + "' is missing");
    if (!fs::is_regular_file(st))
        fail(file, (self ? std::string("not a regular file") : "data file '" + path + "' is not a regular file"));
    const auto size = fs::file_size(path, ec);
    if (ec) fail(file, "cannot read the size of '" + path + "'");
    return size;
}

File::File(const std::string& messageFile, const std::string& path)
    : message_(messageFile), path_(path) {
    regularFileSize(messageFile, path);
    f_ = std::fopen(path.c_str(), "rb");
    if (!f_) fail(messageFile, "cannot open '" + path + "': " + std::strerror(errno));
    struct stat st {};
    if (fstat(fileno(f_), &st) != 0 || !S_ISREG(st.st_mode)) {
        std::fclose(f_);
        f_ = nullptr;
        fail(messageFile, "'" + path + "' is not a regular file");
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
}

File::~File() {
    if (f_) std::fclose(f_);
}

void File::seek(std::uint64_t offset) {
    if (offset > size_ || fseeko(f_, static_cast<off_t>(offset), SEEK_SET) != 0)
        fail(message_, "cannot seek to byte " + std::to_string(offset) + " of '" + path_ + "' (" +
                           std::to_string(size_) + " bytes)");
}

std::size_t File::read(void* dst, std::size_t n) { return std::fread(dst, 1, n, f_); }

void File::readExact(void* dst, std::size_t n, const char* what) {
    if (read(dst, n) != n) fail(message_, std::string("file ends inside the ") + what);
}

std::string readHead(const std::string& path, std::size_t maxBytes) {
    File f(path, path);
    std::string s(static_cast<std::size_t>(std::min<std::uint64_t>(f.size(), maxBytes)), '\0');
    s.resize(f.read(s.data(), s.size()));
    return s;
}

std::string readGzipHead(const std::string& path, std::size_t n) {
    regularFileSize(path, path);
    gzFile g = gzopen(path.c_str(), "rb");
    if (!g) fail(path, "cannot open");
    std::string s(n, '\0');
    const int got = gzread(g, s.data(), static_cast<unsigned>(n));
    int err = 0;
    const char* msg = gzerror(g, &err);
    const std::string m = msg ? msg : "";
    gzclose(g);
    if (got < 0) fail(path, "bad gzip stream: " + m);
    s.resize(static_cast<std::size_t>(got));
    return s;
}

// ---- samples --------------------------------------------------------------------------------
std::size_t sampleSize(SampleType t) {
    switch (t) {
    case SampleType::Int8: case SampleType::UInt8: return 1;
    case SampleType::Int16: case SampleType::UInt16: return 2;
    case SampleType::Int32: case SampleType::UInt32: case SampleType::Float32: return 4;
    case SampleType::Int64: case SampleType::UInt64: case SampleType::Float64: return 8;
    }
    return 1;
}

const char* sampleTypeName(SampleType t) {
    switch (t) {
    case SampleType::Int8: return "int8";
    case SampleType::UInt8: return "uint8";
    case SampleType::Int16: return "int16";
    case SampleType::UInt16: return "uint16";
    case SampleType::Int32: return "int32";
    case SampleType::UInt32: return "uint32";
    case SampleType::Int64: return "int64";
    case SampleType::UInt64: return "uint64";
    case SampleType::Float32: return "float32";
    case SampleType::Float64: return "float64";
    }
    return "?";
}

bool isIntegerSample(SampleType t) { return t != SampleType::Float32 && t != SampleType::Float64; }

std::optional<SampleType> sampleTypeFromName(const std::string& name) {
    const std::string n = lower(name);
    if (n == "uint8" || n == "u8" || n == "uchar" || n == "ubyte") return SampleType::UInt8;
    if (n == "int8" || n == "i8" || n == "char" || n == "byte") return SampleType::Int8;
    if (n == "uint16" || n == "u16" || n == "ushort") return SampleType::UInt16;
    if (n == "int16" || n == "i16" || n == "short") return SampleType::Int16;
    if (n == "uint32" || n == "u32" || n == "uint") return SampleType::UInt32;
    if (n == "int32" || n == "i32" || n == "int") return SampleType::Int32;
    if (n == "uint64" || n == "u64") return SampleType::UInt64;
    if (n == "int64" || n == "i64") return SampleType::Int64;
    if (n == "float32" || n == "float" || n == "f32") return SampleType::Float32;
    if (n == "float64" || n == "double" || n == "f64") return SampleType::Float64;
    return std::nullopt;
}

namespace {
std::pair<double, double> typeRange(SampleType t) {
    switch (t) {
    case SampleType::Int8: return {-128, 127};
    case SampleType::UInt8: return {0, 255};
    case SampleType::Int16: return {-32768, 32767};
    case SampleType::UInt16: return {0, 65535};
    default: return {0, 0};
    }
}
bool integral(double v) { return std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15; }
} // namespace

std::optional<VoxelType> chooseVoxelType(SampleType t, double slope, double inter,
                                         const std::optional<std::pair<double, double>>& range) {
    const bool identity = slope == 1 && inter == 0;
    if (identity) {
        switch (t) {
        case SampleType::UInt8: return VoxelType::UInt8;
        case SampleType::Int8: return VoxelType::Int16;
        case SampleType::UInt16: return VoxelType::UInt16;
        case SampleType::Int16: return VoxelType::Int16;
        case SampleType::Float32: case SampleType::Float64: return VoxelType::Float32;
        default: break;
        }
    }
    if (!isIntegerSample(t) || !integral(slope) || !integral(inter)) return VoxelType::Float32;
    const bool small = sampleSize(t) <= 2;
    if (!range && !small) return std::nullopt;
    const auto [rlo, rhi] = range ? *range : typeRange(t);
    const double a = rlo * slope + inter, b = rhi * slope + inter;
    const double lo = std::min(a, b), hi = std::max(a, b);
    if (lo >= 0 && hi <= 255 && sampleSize(t) == 1) return VoxelType::UInt8;
    if (lo >= 0 && hi <= 65535) return VoxelType::UInt16;
    if (lo >= -32768 && hi <= 32767) return VoxelType::Int16;
    if (!range) return std::nullopt; // the actual values may still fit
    return VoxelType::Float32;
}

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

void distributeBytes(RawSpec& spec) {
    const std::uint64_t total = checkedVoxelCount(spec.file, spec.dims.x, spec.dims.y, spec.dims.z,
                                                  sampleSize(spec.sample)) *
                                sampleSize(spec.sample);
    const std::uint64_t n = spec.pieces.size();
    if (n == 0) fail(spec.file, "no data file");
    if (total % n != 0)
        fail(spec.file, std::to_string(n) + " data files cannot evenly hold " +
                            std::to_string(total) + " bytes of voxels");
    for (auto& p : spec.pieces) p.bytes = total / n;
}

void validateSpec(RawSpec& spec) {
    const std::uint64_t total = checkedVoxelCount(spec.file, spec.dims.x, spec.dims.y, spec.dims.z,
                                                  sampleSize(spec.sample)) *
                                sampleSize(spec.sample);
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

// ---- reading pieces -------------------------------------------------------------------------
struct PieceReader::Source {
    Source(const std::string& msg, const DataPiece& p)
        : file(msg, p.path), message(msg), enc(p.encoding) {
        file.seek(p.fileOffset);
        left = file.size() - p.fileOffset;
        if (p.encodedBytes && p.encodedBytes < left) left = p.encodedBytes;
        if (enc == Encoding::Zlib) {
            in.resize(1 << 16);
            if (inflateInit2(&zs, 15 + 32) != Z_OK) fail(msg, "cannot start zlib");
            zinit = true;
        }
    }
    ~Source() {
        if (zinit) inflateEnd(&zs);
    }
    void refill() {
        if (zs.avail_in > 0 && zs.next_in != in.data()) std::memmove(in.data(), zs.next_in, zs.avail_in);
        const std::size_t room = in.size() - zs.avail_in;
        const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(room, left));
        const std::size_t got = want ? file.read(in.data() + zs.avail_in, want) : 0;
        if (got < want) left = 0;
        else left -= got;
        zs.next_in = in.data();
        zs.avail_in += static_cast<uInt>(got);
    }
    /// Reads up to n decoded bytes; short only at the end of the data.
    std::size_t read(std::uint8_t* dst, std::size_t n) {
        if (enc == Encoding::Raw) {
            const std::size_t m = static_cast<std::size_t>(std::min<std::uint64_t>(n, left));
            const std::size_t got = file.read(dst, m);
            left -= got;
            return got;
        }
        std::size_t produced = 0;
        while (produced < n && !ended) {
            if (zs.avail_in == 0 && left > 0) refill();
            const std::size_t chunk = std::min<std::size_t>(n - produced, 1u << 30);
            zs.next_out = dst + produced;
            zs.avail_out = static_cast<uInt>(chunk);
            const uInt inBefore = zs.avail_in;
            const int r = inflate(&zs, Z_NO_FLUSH);
            const std::size_t out = chunk - zs.avail_out;
            produced += out;
            if (r == Z_STREAM_END) {
                // A gzip file may hold several members one after another.
                if (zs.avail_in < 2 && left > 0) refill();
                if (zs.avail_in >= 2 && zs.next_in[0] == 0x1f && zs.next_in[1] == 0x8b) {
                    inflateReset(&zs);
                } else {
                    ended = true;
                }
            } else if (r == Z_BUF_ERROR || (r == Z_OK && out == 0 && inBefore == zs.avail_in)) {
                if (zs.avail_in == 0 && left == 0) ended = true; // truncated stream
            } else if (r != Z_OK) {
                fail(message, "bad compressed data in '" + file.path() + "': " +
                                  (zs.msg ? zs.msg : "zlib error " + std::to_string(r)));
            }
        }
        return produced;
    }
    std::size_t readFully(std::uint8_t* dst, std::size_t n) {
        std::size_t got = 0;
        while (got < n) {
            const std::size_t r = read(dst + got, n - got);
            if (r == 0) break;
            got += r;
        }
        return got;
    }

    File file;
    std::string message;
    Encoding enc;
    std::uint64_t left = 0; // encoded bytes not yet read from the file
    z_stream zs{};
    bool zinit = false, ended = false;
    std::vector<std::uint8_t> in;
};

PieceReader::PieceReader(const RawSpec& spec) : spec_(spec) {}
PieceReader::~PieceReader() = default;

void PieceReader::openPiece() {
    if (next_ >= spec_.pieces.size()) fail(spec_.file, "more voxel data expected than the data files hold");
    const DataPiece& p = spec_.pieces[next_++];
    src_ = std::make_unique<Source>(spec_.file, p);
    std::vector<std::uint8_t> scratch(static_cast<std::size_t>(std::min<std::uint64_t>(p.skip, 1 << 16)));
    std::uint64_t skip = p.skip;
    while (skip > 0) {
        const std::size_t m = static_cast<std::size_t>(std::min<std::uint64_t>(skip, scratch.size()));
        if (src_->readFully(scratch.data(), m) != m)
            fail(spec_.file, "data in '" + p.path + "' end before the " + std::to_string(p.skip) +
                                 " bytes to skip");
        skip -= m;
    }
    left_ = p.bytes;
}

void PieceReader::read(std::uint8_t* dst, std::size_t n) {
    while (n > 0) {
        if (!src_ || left_ == 0) openPiece();
        const std::size_t m = static_cast<std::size_t>(std::min<std::uint64_t>(n, left_));
        const std::size_t got = src_->readFully(dst, m);
        if (got != m) {
            const DataPiece& p = spec_.pieces[next_ - 1];
            fail(spec_.file, "data in '" + p.path + "' end after " +
                                 std::to_string(p.bytes - left_ + got) + " of " +
                                 std::to_string(p.bytes) + " bytes (truncated)");
        }
        left_ -= m;
        dst += m;
        n -= m;
    }
}

// ---- conversion -----------------------------------------------------------------------------
namespace {
template <class T> inline T loadAs(const std::uint8_t* p, bool swap) {
    T v;
    if (swap) {
        std::uint8_t b[sizeof(T)];
        for (std::size_t i = 0; i < sizeof(T); ++i) b[i] = p[sizeof(T) - 1 - i];
        std::memcpy(&v, b, sizeof(T));
    } else {
        std::memcpy(&v, p, sizeof(T));
    }
    return v;
}

template <class F> void withSampleType(SampleType t, F&& f) {
    switch (t) {
    case SampleType::Int8: f(std::int8_t{}); break;
    case SampleType::UInt8: f(std::uint8_t{}); break;
    case SampleType::Int16: f(std::int16_t{}); break;
    case SampleType::UInt16: f(std::uint16_t{}); break;
    case SampleType::Int32: f(std::int32_t{}); break;
    case SampleType::UInt32: f(std::uint32_t{}); break;
    case SampleType::Int64: f(std::int64_t{}); break;
    case SampleType::UInt64: f(std::uint64_t{}); break;
    case SampleType::Float32: f(float{}); break;
    case SampleType::Float64: f(double{}); break;
    }
}

template <class O> inline void storeAs(std::uint8_t* base, std::size_t idx, double v) {
    O o;
    if constexpr (std::is_floating_point_v<O>) {
        o = static_cast<O>(v);
    } else {
        if (!std::isfinite(v)) v = 0;
        v = std::clamp(std::round(v), static_cast<double>(std::numeric_limits<O>::min()),
                       static_cast<double>(std::numeric_limits<O>::max()));
        o = static_cast<O>(v);
    }
    std::memcpy(base + idx * sizeof(O), &o, sizeof(O));
}

template <class F> void withVoxelType(VoxelType t, F&& f) {
    switch (t) {
    case VoxelType::UInt8: f(std::uint8_t{}); break;
    case VoxelType::UInt16: f(std::uint16_t{}); break;
    case VoxelType::Int16: f(std::int16_t{}); break;
    case VoxelType::Float32: f(float{}); break;
    }
}

bool sameType(SampleType s, VoxelType v) {
    return (s == SampleType::UInt8 && v == VoxelType::UInt8) ||
           (s == SampleType::UInt16 && v == VoxelType::UInt16) ||
           (s == SampleType::Int16 && v == VoxelType::Int16) ||
           (s == SampleType::Float32 && v == VoxelType::Float32);
}
} // namespace

VolumeBuilder::VolumeBuilder(const std::string& file, glm::ivec3 inDims, VoxelType out,
                             glm::dvec3 spacing, const LoadOptions& options, double progressFrom,
                             double progressTo)
    : file_(file), in_(inDims), f_(options.downsample), p0_(progressFrom), p1_(progressTo),
      progress_(options.progress) {
    if (f_ < 1 || f_ > 4096)
        fail(file, "downsample factor " + std::to_string(f_) + " must be between 1 and 4096");
    checkedVoxelCount(file, in_.x, in_.y, in_.z, 1);
    checkSpacing(file, spacing);
    out_ = (in_ + glm::ivec3(f_ - 1)) / f_;
    try {
        vol_ = Volume(out_, out, spacing * static_cast<double>(f_), options.maxBytes);
    } catch (const InputError& e) {
        fail(file, e.what());
    }
    if (f_ > 1) acc_.assign(static_cast<std::size_t>(out_.x) * out_.y, 0.0);
}

void VolumeBuilder::addSlice(const std::uint8_t* samples, SampleType t, bool swap, double slope,
                             double inter) {
    if (z_ >= in_.z) fail(file_, "more slices than the " + std::to_string(in_.z) + " expected");
    const std::size_t n = static_cast<std::size_t>(in_.x) * in_.y;
    const VoxelType vt = vol_.type();
    const bool identity = slope == 1 && inter == 0;
    if (f_ == 1 && identity && sameType(t, vt)) {
        const std::size_t s = voxelSize(vt);
        std::uint8_t* dst = vol_.data() + n * s * static_cast<std::size_t>(z_);
        std::memcpy(dst, samples, n * s);
        if (swap && s > 1)
            for (std::size_t i = 0; i < n; ++i) std::reverse(dst + i * s, dst + (i + 1) * s);
    } else if (f_ == 1) {
        std::uint8_t* base = vol_.data();
        const std::size_t off = n * static_cast<std::size_t>(z_);
        withSampleType(t, [&](auto st) {
            using T = decltype(st);
            withVoxelType(vt, [&](auto ot) {
                using O = decltype(ot);
                for (std::size_t i = 0; i < n; ++i)
                    storeAs<O>(base, off + i,
                               static_cast<double>(loadAs<T>(samples + i * sizeof(T), swap)) * slope + inter);
            });
        });
    } else {
        withSampleType(t, [&](auto st) {
            using T = decltype(st);
            std::size_t i = 0;
            for (int y = 0; y < in_.y; ++y) {
                double* row = acc_.data() + static_cast<std::size_t>(y / f_) * out_.x;
                for (int x = 0; x < in_.x; ++x, ++i)
                    row[x / f_] += static_cast<double>(loadAs<T>(samples + i * sizeof(T), swap)) * slope + inter;
            }
        });
    }
    ++z_;
    if (f_ > 1 && (z_ % f_ == 0 || z_ == in_.z)) flush();
    if (progress_ && !progress_(std::clamp(p0_ + (p1_ - p0_) * z_ / in_.z, 0.0, 1.0))) throw Cancelled();
}

void VolumeBuilder::flush() {
    const int oz = (z_ - 1) / f_;
    const int cz = z_ - oz * f_;
    std::uint8_t* base = vol_.data();
    const std::size_t off = static_cast<std::size_t>(out_.x) * out_.y * oz;
    withVoxelType(vol_.type(), [&](auto ot) {
        using O = decltype(ot);
        for (int y = 0; y < out_.y; ++y) {
            const int cy = std::min(f_, in_.y - y * f_);
            for (int x = 0; x < out_.x; ++x) {
                const int cx = std::min(f_, in_.x - x * f_);
                const std::size_t i = static_cast<std::size_t>(y) * out_.x + x;
                storeAs<O>(base, off + i, acc_[i] / (static_cast<double>(cx) * cy * cz));
            }
        }
    });
    std::fill(acc_.begin(), acc_.end(), 0.0);
}

Volume VolumeBuilder::finish() {
    if (z_ != in_.z)
        fail(file_, "only " + std::to_string(z_) + " of " + std::to_string(in_.z) + " slices were read");
    vol_.updateStatistics();
    return std::move(vol_);
}

// ---- loading a spec -------------------------------------------------------------------------
namespace {
constexpr bool kHostBig = std::endian::native == std::endian::big;

std::size_t sliceBytes(const RawSpec& s, std::size_t maxBytes) {
    const std::uint64_t b = static_cast<std::uint64_t>(s.dims.x) * s.dims.y * sampleSize(s.sample);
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
    auto t = chooseVoxelType(s.sample, s.slope, s.inter, std::nullopt);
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
        b.addSlice(buf.data(), s.sample, swap, s.slope, s.inter);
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
