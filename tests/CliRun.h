#pragma once
// Running halo-render from a test (its target defines HALO_RENDER_EXE): the exit code and what it
// printed, and the files a test writes for it in a folder of its own process.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace halo::test {

struct CliResult {
    int code;         ///< exit code, -1 when it did not exit normally
    std::string err;  ///< stdout and stderr together
};

/// Runs a shell command, stdout and stderr together.
inline CliResult runCommand(const std::string& command) {
    FILE* p = popen((command + " 2>&1").c_str(), "r");
    if (!p) return {-1, "cannot start: " + command};
    std::string out;
    std::array<char, 4096> buf;
    while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
    const int st = pclose(p);
    return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

#ifdef HALO_RENDER_EXE
inline CliResult runHaloRender(const std::string& args) { return runCommand(std::string(HALO_RENDER_EXE) + " " + args); }
#endif

/// A temporary folder of this process: ctest runs the cases of one file in parallel processes,
/// each of which writes its input files when it starts.
inline std::filesystem::path processTempDir(const std::string& prefix) {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / (prefix + std::to_string(getpid()));
    std::filesystem::create_directories(d);
    return d;
}

/// Writes `text` to dir/name; returns the path.
inline std::string writeTextFile(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
    const std::filesystem::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
}

} // namespace halo::test
