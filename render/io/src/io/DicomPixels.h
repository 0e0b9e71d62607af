#pragma once
// Pixel words of decoded DICOM frames: the stored bits of grey images, and colour images turned
// into interleaved 8-bit RGB (DicomReader.cpp reads the files; this only converts their frames).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace halo::io {

/// Masks the stored bits (and sign-extends) in place.
template <class T> void maskBits(std::uint8_t* data, std::size_t n, int stored, int high, bool sign) {
    using U = std::make_unsigned_t<T>;
    const int shift = high + 1 - stored;
    const int bits = static_cast<int>(sizeof(T) * 8);
    if (stored == bits && shift == 0) return;
    const U mask = static_cast<U>(stored >= bits ? ~U(0) : static_cast<U>((U(1) << stored) - 1));
    for (std::size_t i = 0; i < n; ++i) {
        U u;
        std::memcpy(&u, data + i * sizeof(T), sizeof(T));
        u = static_cast<U>((u >> shift) & mask);
        if (sign && stored < bits && (u >> (stored - 1)) & 1) u = static_cast<U>(u | ~mask);
        std::memcpy(data + i * sizeof(T), &u, sizeof(T));
    }
}

/// Whether a colour frame of this photometric interpretation can be turned into RGB once its
/// pixel data are decoded (RGB, YBR_FULL; YBR_FULL_422, YBR_RCT and YBR_ICT exist only in
/// compressed form and decode to RGB or YBR_FULL).
bool isSupportedColorPhotometric(const std::string& photometric);

/// One decoded colour frame of `pixels` pixels, three samples each of `bitsAllocated` (8 or 16,
/// host byte order, `bitsStored` of them used), interleaved or planar (PlanarConfiguration 1),
/// in the `photometric` interpretation (RGB or YBR_FULL, as the data are after decoding), as
/// interleaved 8-bit RGB. YBR_FULL is converted with the equations of DICOM PS3.3 C.7.6.3.1.2.
void colorFrameToRgb(const std::uint8_t* samples, std::size_t pixels, int bitsAllocated, int bitsStored, bool planar,
                     const std::string& photometric, std::vector<std::uint8_t>& rgb);

} // namespace halo::io
