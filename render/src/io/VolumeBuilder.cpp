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

} // namespace halo::io
