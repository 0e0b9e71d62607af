// libFuzzer harness: our DICOM series logic (grouping, sorting, geometry, pixel checks) on top
// of DCMTK's parser. DCMTK itself is not instrumented; ASan/UBSan still watch our code.
// The input is opened as one file, then its folder as a series.
#include "FuzzCommon.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string dir = halo::fuzz::folder() + "/dcm";
    std::filesystem::create_directories(dir);
    halo::fuzz::writeBytes(dir + "/f.dcm", data, size);
    halo::fuzz::exercise(dir + "/f.dcm");
    halo::fuzz::exercise(dir);
    return 0;
}
