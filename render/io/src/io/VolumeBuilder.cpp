// Converting file samples (any type, either byte order, rescaled) into a Volume, slice by slice.
#include "io/IoCommon.h"
#include "io/SampleAccess.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace halo::io {

// ---- conversion -----------------------------------------------------------------------------
namespace {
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
      progress_(options.progress), colorScalar_(options.colorScalar) {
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
    advance();
}

void VolumeBuilder::advance() {
    if (progress_ && !progress_(std::clamp(p0_ + (p1_ - p0_) * z_ / in_.z, 0.0, 1.0))) throw Cancelled();
}

void VolumeBuilder::addColorSlice(const std::uint8_t* samples, SampleType t, bool swap, int components, bool planar) {
    if (z_ >= in_.z) fail(file_, "more slices than the " + std::to_string(in_.z) + " expected");
    if (t != SampleType::UInt8 && t != SampleType::UInt16)
        fail(file_, std::string("colour samples of type ") + sampleTypeName(t) + " are not supported (8- or 16-bit unsigned)");
    if (components != 3 && components != 4) fail(file_, std::to_string(components) + " colour components (3 or 4 expected)");
    if (vol_.type() != VoxelType::UInt8) fail(file_, "a colour volume loads as uint8");
    const std::size_t n = static_cast<std::size_t>(in_.x) * in_.y;
    const std::size_t outSlice = static_cast<std::size_t>(out_.x) * out_.y;
    if (colors_.empty()) {
        colors_.assign(3 * vol_.voxelCount(), 0);
        if (f_ > 1) colorAcc_.assign(3 * outSlice, 0.0);
    }
    auto component = [&](std::size_t pixel, int c) -> double {
        const std::size_t at = planar ? std::size_t(c) * n + pixel : pixel * std::size_t(components) + std::size_t(c);
        if (t == SampleType::UInt8) return samples[at];
        return loadAs<std::uint16_t>(samples + 2 * at, swap) / 257.0;  // 65535 -> 255
    };
    if (f_ == 1) {
        std::uint8_t* dst = colors_.data() + 3 * n * static_cast<std::size_t>(z_);
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) dst[3 * i + std::size_t(c)] = static_cast<std::uint8_t>(std::lround(component(i, c)));
    } else {
        std::size_t i = 0;
        for (int y = 0; y < in_.y; ++y) {
            double* row = colorAcc_.data() + 3 * static_cast<std::size_t>(y / f_) * out_.x;
            for (int x = 0; x < in_.x; ++x, ++i)
                for (int c = 0; c < 3; ++c) row[3 * std::size_t(x / f_) + std::size_t(c)] += component(i, c);
        }
    }
    ++z_;
    if (f_ > 1 && (z_ % f_ == 0 || z_ == in_.z)) flushColors();
    advance();
}

void VolumeBuilder::flushColors() {
    const int oz = (z_ - 1) / f_;
    const int cz = z_ - oz * f_;
    std::uint8_t* dst = colors_.data() + 3 * static_cast<std::size_t>(out_.x) * out_.y * oz;
    for (int y = 0; y < out_.y; ++y) {
        const int cy = std::min(f_, in_.y - y * f_);
        for (int x = 0; x < out_.x; ++x) {
            const int cx = std::min(f_, in_.x - x * f_);
            const std::size_t i = 3 * (static_cast<std::size_t>(y) * out_.x + x);
            for (int c = 0; c < 3; ++c)
                dst[i + std::size_t(c)] = static_cast<std::uint8_t>(std::lround(colorAcc_[i + std::size_t(c)] / (static_cast<double>(cx) * cy * cz)));
        }
    }
    std::fill(colorAcc_.begin(), colorAcc_.end(), 0.0);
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
    if (!colors_.empty()) {
        vol_.setColors(std::move(colors_));
        vol_.deriveScalarFromColor(colorScalar_);  // also updates the statistics
    } else {
        vol_.updateStatistics();
    }
    return std::move(vol_);
}

} // namespace halo::io
