// libFuzzer harness: the NIfTI-1/-2 reader; a gzip-magic input is written as .nii.gz.
#include "FuzzCommon.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool gz = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
    halo::fuzz::runOnFile(data, size, gz ? "f.nii.gz" : "f.nii");
    return 0;
}
