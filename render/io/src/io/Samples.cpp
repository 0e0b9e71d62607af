// Sample types of the file formats: sizes, names, value ranges.
#include "io/IoCommon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace halo::io {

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

} // namespace halo::io
