#pragma once
// Reading one sample of a file's type from bytes in either byte order, and calling a generic
// function with a value of the C++ type that a SampleType names.
#include "io/IoCommon.h"

#include <cstdint>
#include <cstring>

namespace halo::io {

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

} // namespace halo::io
