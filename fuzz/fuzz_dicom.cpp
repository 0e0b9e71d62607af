// libFuzzer harness: our DICOM series logic (grouping, sorting, geometry, pixel checks) on top
// of DCMTK's parser. DCMTK itself is not instrumented; ASan/UBSan still watch our code.
// The input is opened as one file, then its folder as a series; a DICOM SEG is also placed on a
// small scan's grid (the seed's: 8 x 6 x 10 voxels) as a label map.
#include "FuzzCommon.h"

#include "halo/Volume.h"
#include "io/DicomSegReader.h"

namespace {

void exerciseSeg(const std::string& path) {
    static const halo::Volume scan = [] {
        halo::Volume v({8, 6, 10}, halo::VoxelType::UInt8, {0.75, 0.5, 2});
        v.setDirection(glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0)));
        v.origin = {10, 20, 30};
        return v;
    }();
    try {
        if (!halo::io::isDicomSeg(path)) return;
        halo::LabelLoadOptions o;
        o.scan = &scan;  // the scan bounds the label map's size (the SEG's own grid is not bounded as tightly)
        const halo::LabelMap m = halo::io::loadDicomSeg(path, o);
        if (!m.voxels.empty()) { volatile std::uint16_t x = m.voxels.back(); (void)x; }
    } catch (const halo::InputError&) {
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string dir = halo::fuzz::folder() + "/dcm";
    std::filesystem::create_directories(dir);
    halo::fuzz::writeBytes(dir + "/f.dcm", data, size);
    halo::fuzz::exercise(dir + "/f.dcm");
    halo::fuzz::exercise(dir);
    exerciseSeg(dir + "/f.dcm");
    return 0;
}
