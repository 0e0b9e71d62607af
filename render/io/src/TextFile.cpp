// Reading a text file whole, with a size limit, and replacing one atomically (write a temporary
// file beside it, then rename), so a failed save never leaves half a scene.
#include "halo/Error.h"
#include "halo/SceneIO.h"

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace halo {

std::string readTextFile(const std::string& path, std::size_t maxBytes) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path + ": no such file");
    if (fs::is_directory(path, ec)) throw InputError(path + ": is a folder, not a file");
    const auto size = fs::file_size(path, ec);
    if (ec) throw InputError(path + ": cannot read: " + ec.message());
    if (size > maxBytes) throw InputError(path + ": " + std::to_string(size) + " bytes is too large for this kind of file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open for reading");
    std::string text(size, '\0');
    in.read(text.data(), std::streamsize(size));
    if (!in) throw InputError(path + ": read failed");
    return text;
}

void writeFileAtomic(const std::string& path, const std::string& text) {
    const fs::path target(path);
    const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    const fs::path tmp = dir / (".~" + target.filename().string() + ".tmp");
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path + ": cannot write (folder missing or not writable)");
        out.write(text.data(), std::streamsize(text.size()));
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw InputError(path + ": write failed (disk full?)");
        }
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw InputError(path + ": cannot replace the file: " + ec.message());
    }
}

} // namespace halo
