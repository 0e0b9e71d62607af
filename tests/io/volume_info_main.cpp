// halo-volume-info FILE [--mem] [--max-ratio R] [--downsample N]
// Prints formatVolumeInfo for FILE. With --mem also the load's peak memory: the growth of the
// process's peak resident set (VmHWM) over its resident set before the load, divided by the
// voxel bytes of the result. --max-ratio makes it exit 1 when that ratio is larger.
#include "halo/Error.h"
#include "halo/VolumeIO.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

namespace {
long statusKb(const char* key) {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind(key, 0) == 0) return std::strtol(line.c_str() + std::string(key).size(), nullptr, 10);
    return -1;
}
} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: halo-volume-info FILE [--mem] [--max-ratio R] [--downsample N]\n";
        return 2;
    }
    bool mem = false;
    double maxRatio = 0;
    halo::LoadOptions o;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--mem") mem = true;
        else if (a == "--max-ratio" && i + 1 < argc) maxRatio = std::atof(argv[++i]), mem = true;
        else if (a == "--downsample" && i + 1 < argc) o.downsample = std::atoi(argv[++i]);
    }
    try {
        // Reset the peak so it measures this load only.
        { std::ofstream c("/proc/self/clear_refs"); c << "5"; }
        const long before = statusKb("VmRSS:");
        halo::VolumeInfo info;
        halo::Volume v = halo::loadVolume(argv[1], o, &info);
        const long peak = statusKb("VmHWM:");
        std::cout << halo::formatVolumeInfo(v, info);
        if (mem) {
            const double voxelMiB = static_cast<double>(v.byteSize()) / (1 << 20);
            const double grownMiB = (peak - before) / 1024.0;
            const double ratio = grownMiB / voxelMiB;
            std::printf("memory:      voxels %.2f MiB; RSS before load %.2f MiB, peak %.2f MiB; "
                        "peak growth / voxel bytes = %.3f; peak / voxel bytes = %.3f\n",
                        voxelMiB, before / 1024.0, peak / 1024.0, ratio, (peak / 1024.0) / voxelMiB);
            if (maxRatio > 0 && ratio > maxRatio) {
                std::printf("FAIL: ratio %.3f above %.3f\n", ratio, maxRatio);
                return 1;
            }
        }
    } catch (const halo::Error& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
