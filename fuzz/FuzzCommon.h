#pragma once
// Shared by the harnesses: each input is written as a file (with a fixed name) into a private
// folder that also holds a few small data files a header may refer to, then probed and loaded
// with a 64 MiB limit. InputError and Cancelled are expected; anything else is a finding.
#include "halo/Error.h"
#include "halo/VolumeIO.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace halo::fuzz {

inline void writeBytes(const std::string& path, const void* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
}

/// The harness's folder: data.raw (4096 bytes), s1..s4 (1024 bytes each).
inline const std::string& folder() {
    static const std::string dir = [] {
        const char* base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
        std::string d = std::string(base) + "/halo-fuzz-" + std::to_string(::getpid());
        std::filesystem::create_directories(d);
        std::string bytes(4096, '\0');
        for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 7);
        writeBytes(d + "/data.raw", bytes.data(), bytes.size());
        for (int k = 1; k <= 4; ++k) writeBytes(d + "/s" + std::to_string(k), bytes.data(), 1024);
        static const std::string* keep = new std::string(d); // outlives static destructors
        std::atexit([] { std::error_code ec; std::filesystem::remove_all(*keep, ec); });
        return d;
    }();
    return dir;
}

inline void exercise(const std::string& path) {
    LoadOptions o;
    o.maxBytes = std::size_t(64) << 20;
    try {
        (void)probeVolume(path, o);
    } catch (const InputError&) {
    }
    try {
        Volume v = loadVolume(path, o);
        // Touch the result so a bad size shows up under ASan.
        if (v.byteSize()) { volatile std::uint8_t x = v.data()[v.byteSize() - 1]; (void)x; }
    } catch (const InputError&) {
    }
    o.downsample = 3;
    try {
        (void)loadVolume(path, o);
    } catch (const InputError&) {
    }
}

inline void runOnFile(const std::uint8_t* data, std::size_t size, const std::string& name) {
    const std::string path = folder() + "/" + name;
    writeBytes(path, data, size);
    exercise(path);
}

} // namespace halo::fuzz
