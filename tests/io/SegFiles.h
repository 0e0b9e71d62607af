#pragma once
// Writes DICOM Segmentation objects (SEG) for the label tests with DCMTK's dcmseg.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace halo::test {

struct SegSegmentSpec {
    std::string label;
    std::optional<glm::dvec3> rgb;  ///< written as RecommendedDisplayCIELabValue; none: no colour
};

struct SegFrameSpec {
    int segment = 1;
    glm::dvec3 position{0, 0, 0};       ///< ImagePositionPatient
    std::vector<std::uint8_t> pixels;   ///< rows * cols, row by row (binary: 0 / non-zero)
};

struct SegSpec {
    int rows = 6, cols = 8;
    glm::dvec3 rowDir{1, 0, 0}, colDir{0, 1, 0};  ///< ImageOrientationPatient
    glm::dvec2 pixelSpacing{0.5, 0.75};           ///< between rows, between columns
    double sliceThickness = 2;
    bool fractional = false;
    int maxFractional = 255;
    std::vector<SegSegmentSpec> segments;
    std::vector<SegFrameSpec> frames;
};

/// Writes the SEG (Explicit VR Little Endian); throws std::runtime_error when DCMTK refuses.
/// DCMTK 3.6.7 packs binary frames whose pixel count is not a multiple of 8 wrongly: use
/// repackBinaryFrames afterwards for such sizes.
void writeSeg(const std::string& path, const SegSpec& spec);

/// Rewrites a binary SEG's Pixel Data as DICOM packs it (frame after frame, bit by bit, the
/// lowest bit of a byte first) from the spec's frames.
void repackBinaryFrames(const std::string& path, const SegSpec& spec);

/// The DICOM string of a number, as SEG writers put it (up to 10 significant digits).
std::string ds(double v);

} // namespace halo::test
