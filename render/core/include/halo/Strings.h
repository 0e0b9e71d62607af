#pragma once
// Case-insensitive text helpers that the model and the readers share: the model names
// modalities, file extensions and labels (Scene.cpp, LabelMap.cpp), the readers parse headers
// (halo::io uses them under the same names).
#include <string>
#include <string_view>

namespace halo::text {

/// ASCII lower case.
std::string lower(std::string s);
/// True when s ends with suffix, ignoring ASCII case.
bool endsWith(std::string_view s, std::string_view suffix);

} // namespace halo::text
