// libFuzzer harness: the NIfTI-1/-2 reader; a gzip-magic input is written as .nii.gz. An input
// of at least a header's length is also read as a two-file pair (the first 348 bytes as f.hdr, the
// rest as f.img), which reaches the .hdr/.img form and Analyze 7.5 (no magic).
#include "FuzzCommon.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool gz = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
    halo::fuzz::runOnFile(data, size, gz ? "f.nii.gz" : "f.nii");
    if (!gz && size >= 348) {
        halo::fuzz::writeBytes(halo::fuzz::folder() + "/f.img", data + 348, size - 348);
        halo::fuzz::runOnFile(data, 348, "f.hdr");
    }
    return 0;
}
