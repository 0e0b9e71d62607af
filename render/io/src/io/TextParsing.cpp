// Text helpers of the header readers: trimming, words, numbers; and the error every reader throws.
#include "io/IoCommon.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace halo::io {

void fail(const std::string& file, const std::string& problem) {
    throw InputError(file + ": " + problem);
}

// ---- text -----------------------------------------------------------------------------------
std::string trim(std::string_view s) {
    std::size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return std::string(s.substr(a, b - a));
}

std::vector<std::string> splitWords(std::string_view s) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        std::size_t j = i;
        while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
        if (j > i) out.emplace_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

std::optional<double> parseDouble(std::string_view sv) {
    const std::string s = trim(sv);
    if (s.empty() || s.size() > 64) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) return std::nullopt;
    return v;
}

std::optional<std::int64_t> parseInt(std::string_view sv) {
    std::string s = trim(sv);
    if (!s.empty() && s[0] == '+') s.erase(0, 1);
    std::int64_t v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
    return v;
}

std::vector<double> parseNumbers(const std::string& file, const std::string& what,
                                 std::string_view s, std::size_t n) {
    const auto words = splitWords(s);
    if (words.size() < n)
        fail(file, what + " needs " + std::to_string(n) + " numbers (got '" + trim(s) + "')");
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) {
        auto v = parseDouble(words[i]);
        if (!v) fail(file, what + ": '" + words[i] + "' is not a number");
        out.push_back(*v);
    }
    return out;
}

} // namespace halo::io
