#pragma once
// What the image writers share (Image.cpp, LayeredImage.cpp): the extension that picks the
// format, and writing through a temporary file beside the target that only a finished write
// moves into place.
#include <filesystem>
#include <string>

namespace halo::detail {

/// The file's extension in lower case, with its dot (".png").
std::string lowerExtension(const std::string& path);
/// Where a write of `path` goes until it is finished: ".~name.tmp.ext" beside it.
std::filesystem::path temporaryImagePath(const std::string& path);
/// Removes a file if it is there; errors are ignored (cleaning up after a failed write).
void removeQuietly(const std::filesystem::path& p);
/// Moves the finished temporary file onto `path`. Throws InputError naming `path`.
void moveIntoPlace(const std::filesystem::path& tmp, const std::string& path);

} // namespace halo::detail
