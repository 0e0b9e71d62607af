#pragma once
// DICOM Segmentation objects (SEG, SOP Class 1.2.840.10008.5.1.4.1.1.66.4) as label maps
// (DicomSegReader.cpp); loadLabelMap (LabelReader.cpp) hands a SEG to these.
#include "halo/LabelMap.h"

#include <string>

namespace halo::io {

/// True when the file starts like DICOM and says it is a segmentation (SOPClassUID or
/// MediaStorageSOPClassUID Segmentation Storage, or Modality SEG). Reads only the first elements.
bool isDicomSeg(const std::string& path);

/// Reads a SEG: label value = segment number, name = SegmentLabel, colour from
/// RecommendedDisplayCIELabValue (negative components where the file gives none, for the caller's
/// tables and palette). With options.scan the frames are placed on the scan's grid; without, on
/// the segmentation's own grid spanning its frames. Throws InputError naming the file.
LabelMap loadDicomSeg(const std::string& path, const LabelLoadOptions& options);

} // namespace halo::io
