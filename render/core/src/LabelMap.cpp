// The label map model: lookups by voxel, value and name, the palette for unnamed labels, and
// resolving what a scene names (halo label influences, label styles) against a map.
#include "halo/LabelMap.h"

#include "halo/Scene.h"
#include "halo/Strings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace halo {

int LabelMap::at(int i, int j, int k) const {
    if (voxels.empty()) return 0;
    i = std::clamp(i, 0, dims.x - 1);
    j = std::clamp(j, 0, dims.y - 1);
    k = std::clamp(k, 0, dims.z - 1);
    return voxels[index(i, j, k)];
}

int LabelMap::atTexture(const glm::dvec3& t) const {
    if (voxels.empty() || glm::any(glm::lessThan(t, glm::dvec3(0))) || glm::any(glm::greaterThan(t, glm::dvec3(1))))
        return 0;
    const glm::ivec3 v(glm::floor(t * glm::dvec3(dims)));
    return at(v.x, v.y, v.z);
}

int LabelMap::indexOfValue(int value) const {
    const auto it = std::lower_bound(entries.begin() + (entries.empty() ? 0 : 1), entries.end(), value,
                                     [](const LabelEntry& e, int v) { return e.value < v; });
    if (value == 0 && !entries.empty()) return 0;
    return it != entries.end() && it->value == value ? int(it - entries.begin()) : -1;
}

int LabelMap::indexOfName(const std::string& name) const {
    for (std::size_t i = 0; i < entries.size(); ++i)
        if (entries[i].name == name) return int(i);
    const std::string l = text::lower(name);
    for (std::size_t i = 0; i < entries.size(); ++i)
        if (text::lower(entries[i].name) == l) return int(i);
    return -1;
}

glm::dvec3 paletteColor(int v) {
    // Hues a golden angle apart, two lightness levels: neighbouring values differ clearly.
    const double h = std::fmod(v * 0.618033988749895, 1.0) * 6.0;
    const double s = 0.65, l = (v % 2) ? 0.55 : 0.7;
    const double c = (1 - std::fabs(2 * l - 1)) * s, x = c * (1 - std::fabs(std::fmod(h, 2.0) - 1)), m = l - c / 2;
    glm::dvec3 rgb;
    switch (int(h)) {
    case 0: rgb = {c, x, 0}; break;
    case 1: rgb = {x, c, 0}; break;
    case 2: rgb = {0, c, x}; break;
    case 3: rgb = {0, x, c}; break;
    case 4: rgb = {x, 0, c}; break;
    default: rgb = {c, 0, x}; break;
    }
    return rgb + m;
}

std::string formatLabelInfo(const LabelMap& m) {
    std::string s = "file:        " + m.path + "\n";
    s += "dimensions:  " + std::to_string(m.dims.x) + " x " + std::to_string(m.dims.y) + " x " + std::to_string(m.dims.z) + "\n";
    s += "labels:      " + std::to_string(m.entries.size() - 1) + " (and the background)\n";
    for (std::size_t i = 0; i < m.entries.size(); ++i) {
        const LabelEntry& e = m.entries[i];
        char line[512];
        std::snprintf(line, sizeof line, "%6d  %-32s #%02x%02x%02x  %zu voxels\n", e.value, e.name.c_str(),
                      int(std::lround(e.color.r * 255)), int(std::lround(e.color.g * 255)), int(std::lround(e.color.b * 255)),
                      i < m.voxelCounts.size() ? m.voxelCounts[i] : std::size_t(0));
        s += line;
    }
    for (const auto& n : m.notes) s += "note:        " + n + "\n";
    return s;
}

int resolveLabel(const LabelMap& map, const std::string& name, int value) {
    if (!name.empty()) {
        const int i = map.indexOfName(name);
        if (i >= 0) return i;
    }
    return value >= 0 ? map.indexOfValue(value) : -1;
}

std::vector<std::string> labelWarnings(const Scene& scene, const LabelMap* map) {
    std::vector<std::string> out;
    auto describe = [](const std::string& name, int value) {
        return name.empty() ? "label " + std::to_string(value) : "label '" + name + "'";
    };
    for (const HaloParams& h : scene.halos) {
        if (!h.draws() || !h.labelInfluence.enabled) continue;
        if (!map) {
            out.push_back("halo '" + h.name + "' is limited to labels, but no label map is loaded: it shows nothing");
            continue;
        }
        for (const LabelWeight& w : h.labelInfluence.labels)
            if (resolveLabel(*map, w.name, w.value) < 0)
                out.push_back("halo '" + h.name + "': the label map " + map->path + " has no " + describe(w.name, w.value));
    }
    if (map)
        for (const LabelStyle& st : scene.labels.styles)
            if (st.name != kAllLabels && resolveLabel(*map, st.name, st.value) < 0)
                out.push_back("label style: the label map " + map->path + " has no " + describe(st.name, st.value));
    return out;
}

} // namespace halo
