// libFuzzer harness: Voreen's .vvd (XML) and .dat (text) headers; '<' first selects .vvd.
#include "FuzzCommon.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool xml = size >= 1 && data[0] == '<';
    halo::fuzz::runOnFile(data, size, xml ? "f.vvd" : "f.dat");
    return 0;
}
