#pragma once
// The scalar volume model: voxels in their native type, geometry, value range, histogram.
#include <array>
#include <cstdint>
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace halo {

enum class VoxelType { UInt8, UInt16, Int16, Float32 };

/// Bytes per voxel of a type.
std::size_t voxelSize(VoxelType t);
/// "uint8", "uint16", "int16", "float32".
const char* voxelTypeName(VoxelType t);

/// What the scalar values of a colour volume are made of: the colours' luminance (Rec. 709
/// weights on the stored, gamma-encoded components, i.e. luma) or one of the components.
enum class ColorScalar { Luminance, Red, Green, Blue };
/// "luminance", "red", "green", "blue".
const char* colorScalarName(ColorScalar c);
/// The channel a name gives (as colorScalarName writes it); false when it names none.
bool parseColorScalar(const std::string& name, ColorScalar& out);

/// A scalar volume. Voxel (i,j,k) is stored at index i + dims.x*(j + dims.y*k) in native
/// (little-endian host) byte order. Voxel centres lie at (i+0.5)*spacing in the volume's box.
class Volume {
public:
    Volume() = default;
    /// Allocates a zeroed volume. Throws InputError if a dimension is < 1 or the byte size
    /// overflows or exceeds maxBytes.
    Volume(glm::ivec3 dims, VoxelType type, glm::dvec3 spacing = {1, 1, 1},
           std::size_t maxBytes = std::size_t(16) << 30);

    glm::ivec3 dims() const { return dims_; }
    VoxelType type() const { return type_; }
    glm::dvec3 spacing() const { return spacing_; }
    /// Throws InputError unless all components are finite and > 0.
    void setSpacing(glm::dvec3 s);
    /// Columns are the patient-space (LPS) directions of the index axes i, j, k.
    glm::dmat3 direction() const { return direction_; }
    void setDirection(const glm::dmat3& d) { direction_ = d; }
    /// The direction matrix made orthonormal (Gram-Schmidt, keeping the first axis; identity if
    /// degenerate): how the volume's box is turned in world (patient LPS) space for display.
    glm::dmat3 displayAxes() const;

    std::size_t voxelCount() const;
    std::size_t byteSize() const { return data_.size(); }
    std::uint8_t* data() { return data_.data(); }
    const std::uint8_t* data() const { return data_.data(); }

    /// Raw value at a voxel (no range normalisation). NaN is returned as is for float volumes.
    double value(int i, int j, int k) const;
    void setValue(int i, int j, int k, double v);

    /// Recomputes value range and histogram; call after writing voxels. Non-finite float values
    /// are ignored for the range (and later mapped to the range minimum on upload).
    void updateStatistics();
    /// Smallest and largest finite voxel value (after updateStatistics()).
    double minValue() const { return min_; }
    double maxValue() const { return max_; }
    /// Number of non-finite voxels seen by updateStatistics().
    std::size_t nonFiniteCount() const { return nonFinite_; }
    /// Histogram over the normalised value [0,1], 256 bins.
    const std::vector<std::uint64_t>& histogram() const { return histogram_; }

    /// Normalised value in [0,1] over the value range; non-finite values give 0.
    double normalized(double raw) const;
    /// Normalised voxel value (no interpolation).
    double normalizedAt(int i, int j, int k) const { return normalized(value(i, j, k)); }

    /// Physical size of the volume's box, dims * spacing (mm).
    glm::dvec3 extent() const { return glm::dvec3(dims_) * spacing_; }
    /// The smallest spacing component: the "voxel" unit of sample distances and gradients.
    double unitLength() const;

    /// Colour volumes (RGB cryosections, secondary captures, RGB TIFF and NRRD): three bytes a
    /// voxel (R, G, B, 0..255) in voxel order beside the scalar values, which the readers derive
    /// from them (deriveScalarFromColor). Empty for scalar volumes.
    bool hasColor() const { return !colors_.empty(); }
    const std::vector<std::uint8_t>& colors() const { return colors_; }
    /// Sets the colours; throws InputError unless `rgb` holds 3 bytes per voxel.
    void setColors(std::vector<std::uint8_t> rgb);
    /// A voxel's colour, components in [0, 1] (white for a scalar volume).
    glm::dvec3 colorAt(int i, int j, int k) const;
    /// Rewrites the scalar values (the volume must be uint8) from the colours, then updates the
    /// statistics: the luminance rounded to the nearest whole value, or one component.
    void deriveScalarFromColor(ColorScalar c);

    /// Free-form description of where the volume came from ("demo", a path, modality...).
    std::string source;
    std::string modality;
    /// LPS position (mm) of the centre of voxel (0,0,0), where the file says (loadVolume sets it).
    glm::dvec3 origin{0, 0, 0};
    /// Whether the direction matrix is what the file states (a DICOM series, a NIfTI sform or
    /// qform, an NRRD space, a MetaImage matrix). False when the file stores no orientation and
    /// the reader assumed one (LPS for NRRD with only spacings, raw, TIFF stacks, .dat files):
    /// patient letters must then not be shown as if they were certain (sceneOrientationKnown).
    bool orientationKnown = true;

private:
    glm::ivec3 dims_{0, 0, 0};
    VoxelType type_ = VoxelType::UInt8;
    glm::dvec3 spacing_{1, 1, 1};
    glm::dmat3 direction_{1.0};
    std::vector<std::uint8_t> data_;
    std::vector<std::uint8_t> colors_;
    double min_ = 0, max_ = 0;
    std::size_t nonFinite_ = 0;
    std::vector<std::uint64_t> histogram_;
};

} // namespace halo
