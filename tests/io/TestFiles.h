#pragma once
// Helpers that write small volume files for the reader tests.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace halo::test {

namespace fs = std::filesystem;

/// A fresh folder under the system temp dir, removed at the end.
class TempDir {
public:
    explicit TempDir(const std::string& name);
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    std::string sub(const std::string& name) const; // creates a sub-folder
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

void writeFile(const std::string& path, const std::string& bytes);
std::string readFile(const std::string& path);
std::string gzipBytes(const std::string& raw);
std::string zlibBytes(const std::string& raw);

template <class T> std::string bytesOf(const std::vector<T>& v) {
    std::string s(v.size() * sizeof(T), '\0');
    if (!v.empty()) std::memcpy(s.data(), v.data(), s.size());
    return s;
}
template <class T> std::string bytesOfSwapped(const std::vector<T>& v) {
    std::string s = bytesOf(v);
    for (std::size_t i = 0; i < v.size(); ++i)
        for (std::size_t a = 0, b = sizeof(T) - 1; a < b; ++a, --b) std::swap(s[i * sizeof(T) + a], s[i * sizeof(T) + b]);
    return s;
}

/// A ramp volume: value(i,j,k) = (i + 2j + 3k) mod m, as T.
template <class T> std::vector<T> ramp(glm::ivec3 d, int m = 250) {
    std::vector<T> v(static_cast<std::size_t>(d.x) * d.y * d.z);
    std::size_t n = 0;
    for (int k = 0; k < d.z; ++k)
        for (int j = 0; j < d.y; ++j)
            for (int i = 0; i < d.x; ++i) v[n++] = static_cast<T>((i + 2 * j + 3 * k) % m);
    return v;
}

struct NiftiSpec {
    int version = 1;
    glm::ivec3 dims{4, 3, 2};
    int datatype = 2; // uint8
    int bitpix = 8;
    glm::dvec3 pixdim{1, 1, 1};
    double qfac = 1;
    double slope = 0, inter = 0;
    int qformCode = 0, sformCode = 0;
    double quat[3] = {0, 0, 0};
    double qoffset[3] = {0, 0, 0};
    double srow[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    std::int64_t voxOffset = -1; // -1: right after the header (352 / 544)
    int units = 2;               // mm
};
/// Header (plus the 4-byte extension flag) of a single-file NIfTI.
std::string niftiHeader(const NiftiSpec& s);

struct DicomSliceSpec {
    int rows = 8, cols = 6;
    std::string seriesUid = "1.2.3.4.5";
    std::string modality = "CT";
    std::string description = "test series";
    std::string patient = "Test^Patient";
    int seriesNumber = 1;
    glm::dvec3 position{0, 0, 0};
    double orientation[6] = {1, 0, 0, 0, 1, 0};
    bool writePosition = true;
    glm::dvec2 pixelSpacing{0.5, 0.75}; // row spacing, column spacing
    std::string slope = "1", intercept = "0";
    int instance = 1;
    int bitsStored = 12;
    bool signedPixels = false;
};
/// Writes one DICOM slice (Explicit VR Little Endian) with the given 16-bit pixels.
void writeDicomSlice(const std::string& path, const DicomSliceSpec& s, const std::vector<std::uint16_t>& pixels);

} // namespace halo::test
