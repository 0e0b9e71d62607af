// libFuzzer harness: the metaimage reader (header parsing, data layout, decoding).
#include "FuzzCommon.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    halo::fuzz::runOnFile(data, size, "f.mha");
    return 0;
}
