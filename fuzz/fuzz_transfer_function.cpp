// libFuzzer harness: the transfer function readers (Slicer presets.xml, .vp, .vp.json, ParaView
// JSON). The first byte picks the format, the rest is the file's text. InputError is expected;
// anything else is a finding.
#include "halo/Error.h"
#include "halo/TransferFunctionIO.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const auto format = static_cast<halo::TransferFunctionFormat>(data[0] % 4);
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        halo::parseTransferFunctions(text, format, "f");
    } catch (const halo::InputError&) {
    }
    return 0;
}
