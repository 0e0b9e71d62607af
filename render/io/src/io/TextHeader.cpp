#include "io/TextHeader.h"

#include "io/IoCommon.h"

#include <algorithm>

namespace halo::io {

std::optional<std::string> TextHeader::get(const std::string& key) const {
    const std::string k = lower(key);
    for (const auto& [name, value] : fields)
        if (name == k) return value;
    return std::nullopt;
}

namespace {
constexpr std::size_t kFirstRead = 64 << 10;
constexpr std::size_t kMaxHeader = 16 << 20;

/// Parses `text` (the file's first bytes); returns false when it ran out of text before the
/// header ended (more must be read).
bool parse(const std::string& path, const std::string& text, bool wholeFile, TextHeader::Style style,
           TextHeader& h) {
    h = TextHeader{};
    std::size_t pos = 0;
    bool first = true, inList = false;
    while (pos < text.size()) {
        std::size_t nl = text.find('\n', pos);
        if (nl == std::string::npos) {
            if (!wholeFile) return false; // the line may go on
            nl = text.size();
        }
        std::string line = text.substr(pos, nl - pos);
        const std::size_t next = std::min(text.size(), nl + 1);
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find('\0') != std::string::npos)
            fail(path, "binary data inside the text header (line " + std::to_string(h.fields.size() + 1) + ")");
        pos = next;
        if (style == TextHeader::Style::Nrrd && first) {
            h.firstLine = line;
            first = false;
            continue;
        }
        first = false;
        if (inList) {
            if (style == TextHeader::Style::Nrrd && line.empty()) {
                h.blankLineEnded = true;
                h.dataOffset = pos;
                return true;
            }
            h.trailing.push_back(line);
            continue;
        }
        const std::string t = trim(line);
        if (style == TextHeader::Style::Nrrd) {
            if (line.empty()) {
                h.blankLineEnded = true;
                h.dataOffset = pos;
                return true;
            }
            if (t.empty() || t[0] == '#') continue;
            if (const std::size_t kv = line.find(":="); kv != std::string::npos) {  // key/value pairs
                h.keyValues.emplace_back(lower(trim(line.substr(0, kv))), trim(line.substr(kv + 2)));
                continue;
            }
            const std::size_t c = line.find(": ");
            if (c == std::string::npos) {
                // "field:" with an empty value is tolerated only at the end of a line
                if (!line.empty() && line.back() == ':') {
                    h.fields.emplace_back(lower(trim(line.substr(0, line.size() - 1))), "");
                    continue;
                }
                fail(path, "malformed NRRD header line '" + line.substr(0, 80) + "'");
            }
            std::string key = lower(trim(line.substr(0, c)));
            std::string value = trim(line.substr(c + 2));
            if ((key == "data file" || key == "datafile") && value.rfind("LIST", 0) == 0) inList = true;
            h.fields.emplace_back(std::move(key), std::move(value));
        } else if (style == TextHeader::Style::Meta) {
            if (t.empty()) continue;
            const std::size_t e = line.find('=');
            if (e == std::string::npos) fail(path, "malformed MetaImage header line '" + line.substr(0, 80) + "'");
            std::string key = lower(trim(line.substr(0, e)));
            std::string value = trim(line.substr(e + 1));
            const bool last = key == "elementdatafile";
            const bool list = last && value.rfind("LIST", 0) == 0;
            h.fields.emplace_back(std::move(key), std::move(value));
            if (last) {
                h.dataOffset = pos;
                if (!list) return true;
                inList = true;
            }
        } else {
            if (t.empty() || t[0] == '#') continue;
            const std::size_t c = line.find(':');
            if (c == std::string::npos) fail(path, "malformed header line '" + line.substr(0, 80) + "'");
            h.fields.emplace_back(lower(trim(line.substr(0, c))), trim(line.substr(c + 1)));
        }
    }
    if (!wholeFile) return false;
    h.dataOffset = text.size();
    if (style == TextHeader::Style::Nrrd && first) fail(path, "empty file");
    return true;
}
} // namespace

TextHeader readTextHeader(const std::string& path, TextHeader::Style style) {
    File f(path, path);
    std::string text(static_cast<std::size_t>(std::min<std::uint64_t>(f.size(), kFirstRead)), '\0');
    text.resize(f.read(text.data(), text.size()));
    TextHeader h;
    if (parse(path, text, text.size() == f.size(), style, h)) return h;
    // Longer header: read up to the limit.
    const std::size_t more = static_cast<std::size_t>(std::min<std::uint64_t>(f.size(), kMaxHeader));
    const std::size_t have = text.size();
    text.resize(more);
    text.resize(have + f.read(text.data() + have, more - have));
    if (parse(path, text, text.size() == f.size(), style, h)) return h;
    fail(path, "text header does not end within " + std::to_string(kMaxHeader >> 20) + " MiB");
}

std::uint64_t offsetAfterLines(const std::string& file, const std::string& path, std::uint64_t start,
                               std::uint64_t lines) {
    File f(file, path);
    f.seek(start);
    std::vector<char> buf(1 << 16);
    std::uint64_t off = start, seen = 0;
    while (seen < lines) {
        const std::size_t got = f.read(buf.data(), buf.size());
        if (got == 0) fail(file, "line skip " + std::to_string(lines) + " goes past the end of '" + path + "'");
        for (std::size_t i = 0; i < got; ++i)
            if (buf[i] == '\n' && ++seen == lines) return off + i + 1;
        off += got;
    }
    return off;
}

} // namespace halo::io
