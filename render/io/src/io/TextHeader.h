#pragma once
// Line-based "key: value" / "Key = Value" headers (NRRD, MetaImage, Voreen .dat).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace halo::io {

struct TextHeader {
    enum class Style {
        Nrrd,   ///< magic line, "key: value", '#' comments, ends at a blank line (or the file's end)
        Meta,   ///< "Key = Value", ends after the ElementDataFile line
        Voreen, ///< "Key: value", '#' comments, the whole file
    };
    std::string firstLine;
    std::vector<std::pair<std::string, std::string>> fields; ///< keys lower-cased and trimmed
    std::vector<std::pair<std::string, std::string>> keyValues; ///< NRRD "key:=value" pairs, keys lower-cased
    std::vector<std::string> trailing; ///< lines after a "data file: LIST"/"ElementDataFile = LIST"
    bool blankLineEnded = false;       ///< NRRD: a blank line ended the header
    std::uint64_t dataOffset = 0;      ///< first byte after the header
    /// First value of a key (case-insensitive), trimmed.
    std::optional<std::string> get(const std::string& key) const;
};

/// Reads and splits a header; fails (naming the file) on binary junk, lines without a separator,
/// or a header longer than 16 MiB.
TextHeader readTextHeader(const std::string& path, TextHeader::Style style);

/// Byte offset just after `lines` newlines counted from `start` in `path`. Fails when the file
/// ends first.
std::uint64_t offsetAfterLines(const std::string& file, const std::string& path, std::uint64_t start,
                               std::uint64_t lines);

} // namespace halo::io
