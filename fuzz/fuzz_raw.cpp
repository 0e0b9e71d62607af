// libFuzzer harness: raw files whose name carries dims/type, and the binary VolVis .dat.
// Input: first line = file name (letters, digits, '_', 'x', '.', '-' kept), rest = content.
// A name ending in ".dat" exercises the VolVis/Voreen .dat detection.
#include "FuzzCommon.h"

#include <algorithm>
#include <cctype>
#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::uint8_t* nl = static_cast<const std::uint8_t*>(std::memchr(data, '\n', std::min<std::size_t>(size, 80)));
    std::string name;
    std::size_t skip = 0;
    if (nl) {
        for (const std::uint8_t* p = data; p < nl; ++p)
            if (std::isalnum(*p) || *p == '_' || *p == '.' || *p == '-') name += static_cast<char>(*p);
        skip = static_cast<std::size_t>(nl - data) + 1;
    }
    if (name.empty() || name == "." || name == ".." || name == "data.raw" || name[0] == 's') name = "v_" + name;
    if (name.find('.') == std::string::npos) name += ".raw";
    halo::fuzz::runOnFile(data + skip, size - skip, name);
    return 0;
}
