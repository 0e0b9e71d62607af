// Files: paths, sizes, an open file with exact reads, the first bytes of a (gzipped) file.
#include "io/IoCommon.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include <sys/stat.h>

namespace fs = std::filesystem;

namespace halo::io {

// ---- files ----------------------------------------------------------------------------------
std::string parentDir(const std::string& path) {
    const fs::path p(path);
    return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

std::string joinPath(const std::string& dir, const std::string& name) {
    const fs::path n(name);
    if (n.is_absolute()) return name;
    return (fs::path(dir) / n).string();
}

std::uint64_t regularFileSize(const std::string& file, const std::string& path) {
    std::error_code ec;
    const auto st = fs::status(path, ec);
    const bool self = file == path;
    if (ec || !fs::exists(st))
        fail(file, self ? std::string("file not found") : "data file '" + path + "' is missing");
    if (!fs::is_regular_file(st))
        fail(file, (self ? std::string("not a regular file") : "data file '" + path + "' is not a regular file"));
    const auto size = fs::file_size(path, ec);
    if (ec) fail(file, "cannot read the size of '" + path + "'");
    return size;
}

File::File(const std::string& messageFile, const std::string& path)
    : message_(messageFile), path_(path) {
    regularFileSize(messageFile, path);
    f_ = std::fopen(path.c_str(), "rb");
    if (!f_) fail(messageFile, "cannot open '" + path + "': " + std::strerror(errno));
    struct stat st {};
    if (fstat(fileno(f_), &st) != 0 || !S_ISREG(st.st_mode)) {
        std::fclose(f_);
        f_ = nullptr;
        fail(messageFile, "'" + path + "' is not a regular file");
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
}

File::~File() {
    if (f_) std::fclose(f_);
}

void File::seek(std::uint64_t offset) {
    if (offset > size_ || fseeko(f_, static_cast<off_t>(offset), SEEK_SET) != 0)
        fail(message_, "cannot seek to byte " + std::to_string(offset) + " of '" + path_ + "' (" +
                           std::to_string(size_) + " bytes)");
}

std::size_t File::read(void* dst, std::size_t n) { return std::fread(dst, 1, n, f_); }

void File::readExact(void* dst, std::size_t n, const char* what) {
    if (read(dst, n) != n) fail(message_, std::string("file ends inside the ") + what);
}

std::string readHead(const std::string& path, std::size_t maxBytes) {
    File f(path, path);
    std::string s(static_cast<std::size_t>(std::min<std::uint64_t>(f.size(), maxBytes)), '\0');
    s.resize(f.read(s.data(), s.size()));
    return s;
}

std::string readGzipHead(const std::string& path, std::size_t n) {
    regularFileSize(path, path);
    gzFile g = gzopen(path.c_str(), "rb");
    if (!g) fail(path, "cannot open");
    std::string s(n, '\0');
    const int got = gzread(g, s.data(), static_cast<unsigned>(n));
    int err = 0;
    const char* msg = gzerror(g, &err);
    const std::string m = msg ? msg : "";
    gzclose(g);
    if (got < 0) fail(path, "bad gzip stream: " + m);
    s.resize(static_cast<std::size_t>(got));
    return s;
}

} // namespace halo::io
