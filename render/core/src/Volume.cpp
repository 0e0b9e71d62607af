#include "halo/Volume.h"

#include "halo/Error.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace halo {

std::size_t voxelSize(VoxelType t) {
    switch (t) {
    case VoxelType::UInt8: return 1;
    case VoxelType::UInt16:
    case VoxelType::Int16: return 2;
    case VoxelType::Float32: return 4;
    }
    return 1;
}

const char* voxelTypeName(VoxelType t) {
    switch (t) {
    case VoxelType::UInt8: return "uint8";
    case VoxelType::UInt16: return "uint16";
    case VoxelType::Int16: return "int16";
    case VoxelType::Float32: return "float32";
    }
    return "?";
}

const char* colorScalarName(ColorScalar c) {
    switch (c) {
    case ColorScalar::Luminance: return "luminance";
    case ColorScalar::Red: return "red";
    case ColorScalar::Green: return "green";
    case ColorScalar::Blue: return "blue";
    }
    return "?";
}

bool parseColorScalar(const std::string& name, ColorScalar& out) {
    for (ColorScalar c : {ColorScalar::Luminance, ColorScalar::Red, ColorScalar::Green, ColorScalar::Blue})
        if (name == colorScalarName(c)) {
            out = c;
            return true;
        }
    return false;
}

Volume::Volume(glm::ivec3 dims, VoxelType type, glm::dvec3 spacing, std::size_t maxBytes)
    : dims_(dims), type_(type) {
    if (dims.x < 1 || dims.y < 1 || dims.z < 1)
        throw InputError("volume dimensions must be at least 1 (got " + std::to_string(dims.x) +
                         "x" + std::to_string(dims.y) + "x" + std::to_string(dims.z) + ")");
    const unsigned __int128 bytes = static_cast<unsigned __int128>(dims.x) * dims.y * dims.z *
                                    voxelSize(type);
    if (bytes > maxBytes)
        throw InputError("volume of " + std::to_string(dims.x) + "x" + std::to_string(dims.y) +
                         "x" + std::to_string(dims.z) + " " + voxelTypeName(type) + " needs " +
                         std::to_string(static_cast<double>(bytes) / (1 << 20)) +
                         " MiB, more than the limit of " + std::to_string(maxBytes >> 20) + " MiB");
    setSpacing(spacing);
    data_.assign(static_cast<std::size_t>(bytes), 0);
    histogram_.assign(256, 0);
}

void Volume::setSpacing(glm::dvec3 s) {
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(s[a]) || s[a] <= 0)
            throw InputError("voxel spacing must be finite and positive (axis " +
                             std::to_string(a) + " is " + std::to_string(s[a]) + ")");
    spacing_ = s;
}

std::size_t Volume::voxelCount() const {
    return static_cast<std::size_t>(dims_.x) * dims_.y * dims_.z;
}

glm::dmat3 Volume::displayAxes() const {
    glm::dvec3 a = direction_[0], b = direction_[1], c = direction_[2];
    const double la = glm::length(a);
    if (!(la > 1e-9) || !std::isfinite(la)) return glm::dmat3(1.0);
    a /= la;
    b -= glm::dot(b, a) * a;
    const double lb = glm::length(b);
    if (!(lb > 1e-9)) return glm::dmat3(1.0);
    b /= lb;
    const glm::dvec3 n = glm::cross(a, b);
    c = glm::dot(c, n) < 0 ? -n : n;  // keep the file's handedness
    return glm::dmat3(a, b, c);
}

double Volume::unitLength() const { return std::min({spacing_.x, spacing_.y, spacing_.z}); }

namespace {
inline std::size_t index(glm::ivec3 d, int i, int j, int k) {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(d.x) * (static_cast<std::size_t>(j) +
                                            static_cast<std::size_t>(d.y) * k);
}
} // namespace

double Volume::value(int i, int j, int k) const {
    const std::size_t n = index(dims_, i, j, k);
    switch (type_) {
    case VoxelType::UInt8: return data_[n];
    case VoxelType::UInt16: { std::uint16_t v; std::memcpy(&v, &data_[2 * n], 2); return v; }
    case VoxelType::Int16: { std::int16_t v; std::memcpy(&v, &data_[2 * n], 2); return v; }
    case VoxelType::Float32: { float v; std::memcpy(&v, &data_[4 * n], 4); return v; }
    }
    return 0;
}

void Volume::setValue(int i, int j, int k, double v) {
    const std::size_t n = index(dims_, i, j, k);
    switch (type_) {
    case VoxelType::UInt8: data_[n] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); break;
    case VoxelType::UInt16: { auto x = static_cast<std::uint16_t>(std::clamp(std::lround(v), 0L, 65535L)); std::memcpy(&data_[2 * n], &x, 2); break; }
    case VoxelType::Int16: { auto x = static_cast<std::int16_t>(std::clamp(std::lround(v), -32768L, 32767L)); std::memcpy(&data_[2 * n], &x, 2); break; }
    case VoxelType::Float32: { auto x = static_cast<float>(v); std::memcpy(&data_[4 * n], &x, 4); break; }
    }
}

void Volume::updateStatistics() {
    const std::size_t n = voxelCount();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    nonFinite_ = 0;
    auto scan = [&](auto* p) {
        for (std::size_t i = 0; i < n; ++i) {
            const double v = static_cast<double>(p[i]);
            if (!std::isfinite(v)) { ++nonFinite_; continue; }
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    };
    // The data buffer is suitably aligned (vector<uint8_t> from operator new).
    switch (type_) {
    case VoxelType::UInt8: scan(reinterpret_cast<const std::uint8_t*>(data_.data())); break;
    case VoxelType::UInt16: scan(reinterpret_cast<const std::uint16_t*>(data_.data())); break;
    case VoxelType::Int16: scan(reinterpret_cast<const std::int16_t*>(data_.data())); break;
    case VoxelType::Float32: scan(reinterpret_cast<const float*>(data_.data())); break;
    }
    if (!(lo <= hi)) lo = hi = 0; // all non-finite or empty
    min_ = lo;
    max_ = hi;
    histogram_.assign(256, 0);
    auto fill = [&](auto* p) {
        for (std::size_t i = 0; i < n; ++i) {
            const double v = static_cast<double>(p[i]);
            if (!std::isfinite(v)) continue;
            const int b = std::min(255, static_cast<int>(normalized(v) * 256.0));
            ++histogram_[b];
        }
    };
    switch (type_) {
    case VoxelType::UInt8: fill(reinterpret_cast<const std::uint8_t*>(data_.data())); break;
    case VoxelType::UInt16: fill(reinterpret_cast<const std::uint16_t*>(data_.data())); break;
    case VoxelType::Int16: fill(reinterpret_cast<const std::int16_t*>(data_.data())); break;
    case VoxelType::Float32: fill(reinterpret_cast<const float*>(data_.data())); break;
    }
}

double Volume::normalized(double raw) const {
    if (!std::isfinite(raw)) return 0.0;
    if (max_ <= min_) return 0.0;
    return std::clamp((raw - min_) / (max_ - min_), 0.0, 1.0);
}

void Volume::setColors(std::vector<std::uint8_t> rgb) {
    if (!rgb.empty() && rgb.size() != 3 * voxelCount())
        throw InputError("colour data hold " + std::to_string(rgb.size()) + " bytes; " + std::to_string(dims_.x) + "x" +
                         std::to_string(dims_.y) + "x" + std::to_string(dims_.z) + " voxels need " +
                         std::to_string(3 * voxelCount()));
    colors_ = std::move(rgb);
}

glm::dvec3 Volume::colorAt(int i, int j, int k) const {
    if (colors_.empty()) return glm::dvec3(1.0);
    const std::uint8_t* c = &colors_[3 * index(dims_, i, j, k)];
    return glm::dvec3(c[0], c[1], c[2]) / 255.0;
}

void Volume::deriveScalarFromColor(ColorScalar c) {
    if (colors_.empty()) return;
    if (type_ != VoxelType::UInt8) throw InputError("a colour volume's scalar values must be uint8");
    const std::size_t n = voxelCount();
    for (std::size_t v = 0; v < n; ++v) {
        const std::uint8_t* p = &colors_[3 * v];
        switch (c) {
        case ColorScalar::Luminance:
            // Rec. 709 luma weights (ITU-R BT.709-6, item 3.2), on the stored components.
            data_[v] = static_cast<std::uint8_t>(std::lround(0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]));
            break;
        case ColorScalar::Red: data_[v] = p[0]; break;
        case ColorScalar::Green: data_[v] = p[1]; break;
        case ColorScalar::Blue: data_[v] = p[2]; break;
        }
    }
    updateStatistics();
}

} // namespace halo
