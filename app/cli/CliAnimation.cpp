// halo-render's animation options: --sweep, and the animation a run renders (--turntable
// options, --animation FILE, the sweeps), checked against the scene.
#include "CliAnimation.h"

#include "halo/Error.h"

#include <cmath>
#include <cstdlib>

std::optional<halo::HaloSweep> parseSweep(const std::string& v, std::string& why) {
    why = "HALO:PARAMETER:FROM:TO, e.g. 1:opacity:0:1 or 2:focusPoint:-30,0,0:30,0,0 (got '" + v + "')";
    std::vector<std::string> parts;
    std::size_t at = 0;
    for (std::size_t c; (c = v.find(':', at)) != std::string::npos; at = c + 1) parts.push_back(v.substr(at, c - at));
    parts.push_back(v.substr(at));
    if (parts.size() != 4) return std::nullopt;
    halo::HaloSweep w;
    char* end = nullptr;
    const long h = std::strtol(parts[0].c_str(), &end, 10);
    if (end == parts[0].c_str() || *end || h < 1 || h > halo::kMaxHalos) return std::nullopt;
    w.halo = int(h) - 1;
    w.parameter = parts[1];
    if (!halo::isSweepParameter(w.parameter)) {
        why = halo::unknownSweepParameter(w.parameter);
        return std::nullopt;
    }
    const int n = w.parameter == "focusPoint" ? 3 : 1;
    for (int k = 0; k < 2; ++k) {
        const std::string& txt = parts[std::size_t(2 + k)];
        glm::dvec3& out = k == 0 ? w.from : w.to;
        out = glm::dvec3(0);
        std::size_t pos = 0;
        for (int c = 0; c < n; ++c) {
            const std::size_t comma = c < n - 1 ? txt.find(',', pos) : txt.size();
            if (comma == std::string::npos) return std::nullopt;
            const std::string num = txt.substr(pos, comma - pos);
            char* e = nullptr;
            out[c] = std::strtod(num.c_str(), &e);
            if (num.empty() || *e || !std::isfinite(out[c])) return std::nullopt;
            pos = comma + 1;
        }
        if (n == 1 && txt.find(',') != std::string::npos) return std::nullopt;
    }
    return w;
}

halo::Turntable animationForRun(const halo::Turntable& options, const std::string& animationFile,
                                const std::vector<halo::HaloSweep>& sweeps, const halo::Scene& scene,
                                const halo::Volume& volume) {
    halo::Turntable t = animationFile.empty() ? options : halo::readAnimationFile(animationFile);
    t.sweeps.insert(t.sweeps.end(), sweeps.begin(), sweeps.end());
    halo::resolveKeyViews(t, scene, volume);
    halo::validateAnimation(t, scene);
    return t;
}
