#pragma once
// Internal: a DICOM series' slice headers made into one volume's description (DicomPlan.cpp):
// the checks that the slices belong together, their order along the slice normal, the spacing
// with its gaps, and the stored and loaded sample types. DicomReader.cpp finds the slices and
// loads the pixels the plan orders.
#include "io/DicomSlice.h"
#include "io/IoCommon.h"

namespace halo::io {

struct DicomPlan {
    VolumeInfo info;                  ///< what probeDicom reports; notes appended
    std::vector<DicomSlice> slices;   ///< in stacking order
    SampleType stored = SampleType::UInt16;
};

/// Orders and checks a series' slices (its main stack: keepMainStack first) into plan.slices
/// and fills plan.info's dimensions, geometry, orientation and types. Fails naming `label`
/// (what the user opened) and the files that disagree.
void planSeries(std::vector<DicomSlice> slices, const std::string& label, const std::string& uid, DicomPlan& plan);

} // namespace halo::io
