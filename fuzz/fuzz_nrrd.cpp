// libFuzzer harness: the nrrd reader (header parsing, data layout, decoding).
#include "FuzzCommon.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    halo::fuzz::runOnFile(data, size, "f.nrrd");
    return 0;
}
