#pragma once
// Segmentation label maps beside a scan (Bruckner & Groeller 2007, Section 3.1: the halo transfer
// function "could be easily extended to include segmentation information"): the label volume on
// the scan's grid, the names and colours of its labels, and the readers for the files atlases and
// segmentation tools write. docs/labels.md says which file holds what.
//
// Every function here throws halo::InputError for a file that cannot be used; the message starts
// with the path of the offending file (and the line, for tables) and says what is wrong.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace halo {

class Volume;
struct Scene;

/// One label: its value in the file, its name and colour (linear RGB in [0,1]).
struct LabelEntry {
    int value = 0;
    std::string name;
    glm::dvec3 color{1, 1, 1};
    bool operator==(const LabelEntry&) const = default;
};

/// The most distinct labels a map may hold (one lookup-table texel each on the GPU).
constexpr int kMaxLabels = 16384;

/// A label map. Voxels hold a dense index into `entries` (0 is the background, value 0, present
/// or not), in the scan's voxel order: index i + dims.x * (j + dims.y * k).
class LabelMap {
public:
    glm::ivec3 dims{0, 0, 0};
    glm::dvec3 spacing{1, 1, 1};
    glm::dmat3 direction{1.0};  ///< columns: LPS directions of the index axes
    glm::dvec3 origin{0, 0, 0}; ///< LPS position of voxel (0,0,0)'s centre
    std::vector<std::uint16_t> voxels;
    /// entries[0] is the background; then one per label value the map holds, by value.
    std::vector<LabelEntry> entries;
    std::vector<std::size_t> voxelCounts;  ///< per entry
    std::string path;
    std::vector<std::string> notes;  ///< things the user should know (tables used, unnamed labels)

    std::size_t index(int i, int j, int k) const {
        return std::size_t(i) + std::size_t(dims.x) * (std::size_t(j) + std::size_t(dims.y) * std::size_t(k));
    }
    /// Dense index at a voxel (clamped to the grid).
    int at(int i, int j, int k) const;
    /// Dense index of a label value, or -1 when the map does not hold it.
    int indexOfValue(int value) const;
    /// Dense index of a label name (exact, else case-insensitive), or -1.
    int indexOfName(const std::string& name) const;
    /// The label at texture coordinates t (nearest voxel), dense index; 0 outside the box.
    int atTexture(const glm::dvec3& t) const;
};

struct LabelLoadOptions {
    /// Colour tables and name lists to read (LabelMap.h, readLabelTable). Empty: the ones beside
    /// the label file that share its name (aal.nii.gz -> aal.nii.txt, aal.nii.lut, aal.txt,
    /// aal.lut, aal.label), and a .seg.nrrd's own segment names.
    std::vector<std::string> tables;
    /// Called with the fraction done; return false to cancel (throws Cancelled).
    std::function<bool(double)> progress;
    /// The scan the labels belong to. A DICOM SEG's frames are placed on its grid (the result has
    /// the scan's dims, spacing, direction and origin; voxels no frame covers are 0), or the load
    /// fails saying why they do not fit. Null: a SEG gets its own grid spanning its frames. Other
    /// formats ignore it (conformLabelGrid checks them).
    const Volume* scan = nullptr;
};

/// Loads a label map: NIfTI, NRRD (with Slicer's .seg.nrrd segment names and colours), MetaImage
/// or any format loadVolume reads, holding whole numbers 0..65535; or a DICOM Segmentation
/// (SEG, binary or fractional: label value = segment number, name = SegmentLabel, colour =
/// RecommendedDisplayCIELabValue; where segments overlap the higher number wins; a fractional
/// voxel belongs where it holds at least half the MaximumFractionalValue). Fails on a truncated
/// file, fractional, negative or too large values, more than kMaxLabels labels, a bad table, or
/// a SEG without frames or segments, with frames of undefined segments or off the scan's grid.
LabelMap loadLabelMap(const std::string& path, const LabelLoadOptions& options = {});

/// Reads a colour table or name list; the format is told from its content:
///  - MRIcron .lut: exactly 768 bytes, 256 red, 256 green, 256 blue values (index = value);
///  - ITK-SNAP label description: `IDX R G B A VIS MSH "NAME"` lines, '#' comments;
///  - FreeSurfer colour table: `value name R G B A` lines;
///  - a name list such as aal.nii.txt: `value name [code]` lines.
/// Entries missing a name or a colour have them empty / negative (-1) for merging.
std::vector<LabelEntry> readLabelTable(const std::string& path);

/// Fails (naming the label file and what differs: dimensions, spacing, direction or origin)
/// unless the label map lies on the scan's grid (as loadVolume read it).
void checkLabelGrid(const LabelMap& labels, const Volume& scan);

/// The label map on the scan's grid: itself when it lies there, else the same voxels reindexed
/// when its grid is the scan's with the axes permuted or flipped (the same points in space, an
/// exact resampling: a map saved in another orientation). Otherwise fails as checkLabelGrid.
LabelMap conformLabelGrid(LabelMap labels, const Volume& scan);

/// The dense index of the label a scene names: by name (exact, then ignoring case), else by value;
/// -1 when the map holds neither.
int resolveLabel(const LabelMap& map, const std::string& name, int value);

/// What a scene asks of labels that `map` cannot give (halos limited to labels with no map loaded,
/// names and values the map does not hold), one sentence each; empty when all resolve.
std::vector<std::string> labelWarnings(const Scene& scene, const LabelMap* map);

/// The text `halo-render --label-info FILE` prints: the file, its grid, then one line a label:
/// value, name, colour (hex), voxel count; and the notes.
std::string formatLabelInfo(const LabelMap& map);

/// A distinct colour for label value v (for labels no table colours).
glm::dvec3 paletteColor(int v);

} // namespace halo
