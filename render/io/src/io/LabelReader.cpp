// Label maps and their tables (halo/LabelMap.h): the voxels through the volume readers, checked
// to be whole label values (a DICOM SEG through io/DicomSegReader.cpp); names and colours from a
// .seg.nrrd header, MRIcron .lut, ITK-SNAP label descriptions, FreeSurfer colour tables and plain
// name lists.
#include "halo/LabelMap.h"

#include "halo/Volume.h"
#include "halo/VolumeIO.h"
#include "io/DicomSegReader.h"
#include "io/IoCommon.h"
#include "io/TextHeader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace halo {

namespace {

constexpr glm::dvec3 kNoColor{-1, -1, -1};

std::string lineRef(const std::string& path, int line) { return path + ":" + std::to_string(line); }

int labelValue(const std::string& path, int line, const std::string& tok) {
    const auto v = io::parseInt(tok);
    if (!v || *v < 0 || *v > 65535)
        io::fail(lineRef(path, line), "'" + tok + "' is not a label value (a whole number 0..65535)");
    return int(*v);
}

double colorByte(const std::string& path, int line, const std::string& tok) {
    const auto v = io::parseInt(tok);
    if (!v || *v < 0 || *v > 255) io::fail(lineRef(path, line), "'" + tok + "' is not a colour component 0..255");
    return double(*v) / 255.0;
}

std::vector<LabelEntry> readMricronLut(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<LabelEntry> out(256);
    for (int i = 0; i < 256; ++i) {
        out[std::size_t(i)].value = i;
        for (int c = 0; c < 3; ++c) out[std::size_t(i)].color[c] = static_cast<unsigned char>(bytes[std::size_t(c * 256 + i)]) / 255.0;
    }
    return out;
}

// One line of a text table, or nothing for blanks and comments.
std::optional<LabelEntry> parseTableLine(const std::string& path, int n, const std::string& raw) {
    const std::string line = io::trim(raw);
    if (line.empty() || line[0] == '#') return std::nullopt;
    LabelEntry e;
    e.color = kNoColor;
    const std::size_t q = line.find('"');
    if (q != std::string::npos) {  // ITK-SNAP: IDX R G B A VIS MSH "LABEL"
        const std::size_t q2 = line.find('"', q + 1);
        if (q2 == std::string::npos) io::fail(lineRef(path, n), "the label name's closing quote is missing");
        const auto w = io::splitWords(std::string_view(line).substr(0, q));
        if (w.size() != 7 || !io::trim(std::string_view(line).substr(q2 + 1)).empty())
            io::fail(lineRef(path, n), "expected an ITK-SNAP label line: IDX R G B A VIS MSH \"NAME\"");
        e.value = labelValue(path, n, w[0]);
        for (int c = 0; c < 3; ++c) e.color[c] = colorByte(path, n, w[std::size_t(c + 1)]);
        const auto a = io::parseDouble(w[4]);
        if (!a || *a < 0 || *a > 1) io::fail(lineRef(path, n), "'" + w[4] + "' is not an opacity 0..1");
        for (int c = 5; c < 7; ++c)
            if (w[std::size_t(c)] != "0" && w[std::size_t(c)] != "1")
                io::fail(lineRef(path, n), "'" + w[std::size_t(c)] + "' is not a 0/1 flag");
        e.name = line.substr(q + 1, q2 - q - 1);
        return e;
    }
    const auto w = io::splitWords(line);
    if (w.size() == 2 || w.size() == 3) {  // value name [code]
        e.value = labelValue(path, n, w[0]);
        e.name = w[1];
        if (w.size() == 3 && !io::parseInt(w[2]))
            io::fail(lineRef(path, n), "expected 'value name [code]', and '" + w[2] + "' is not a number");
        return e;
    }
    if (w.size() == 5 || w.size() == 6) {  // FreeSurfer: value name R G B [A]
        e.value = labelValue(path, n, w[0]);
        e.name = w[1];
        for (int c = 0; c < 3; ++c) e.color[c] = colorByte(path, n, w[std::size_t(c + 2)]);
        if (w.size() == 6) colorByte(path, n, w[5]);
        return e;
    }
    io::fail(lineRef(path, n), "expected 'value name [code]', 'value name R G B A' or an ITK-SNAP line "
                               "'IDX R G B A VIS MSH \"NAME\"'");
}

bool looksBinary(const std::string& bytes) {
    for (unsigned char c : bytes)
        if (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t')) return true;
    return false;
}

// Slicer's segmentation header: SegmentN_Name, SegmentN_Color ("r g b" in 0..1), _LabelValue,
// _Layer (a file with several layers stores overlapping segments in a 4D array).
std::vector<LabelEntry> readSegNrrdSegments(const std::string& path) {
    const io::TextHeader h = io::readTextHeader(path, io::TextHeader::Style::Nrrd);
    std::map<int, LabelEntry> segs;
    std::map<int, bool> haveValue;
    for (const auto& [key, value] : h.keyValues) {
        if (key.rfind("segment", 0) != 0) continue;
        std::size_t i = 7;
        while (i < key.size() && std::isdigit(static_cast<unsigned char>(key[i]))) ++i;
        if (i == 7 || i >= key.size() || key[i] != '_') continue;
        const int n = std::stoi(key.substr(7, i - 7));
        const std::string what = key.substr(i + 1);
        LabelEntry& e = segs[n];
        if (segs.size() > std::size_t(kMaxLabels)) io::fail(path, "more than " + std::to_string(kMaxLabels) + " segments");
        if (what == "name") e.name = io::trim(value);
        else if (what == "color") {
            const auto c = io::parseNumbers(path, key, value, 3);
            for (int k = 0; k < 3; ++k) {
                if (!(c[std::size_t(k)] >= 0 && c[std::size_t(k)] <= 1)) io::fail(path, key + ": colour components must lie in 0..1");
                e.color[k] = c[std::size_t(k)];
            }
        } else if (what == "labelvalue") {
            const auto v = io::parseInt(value);
            if (!v || *v < 0 || *v > 65535) io::fail(path, key + ": '" + value + "' is not a label value 0..65535");
            e.value = int(*v);
            haveValue[n] = true;
        } else if (what == "layer") {
            const auto v = io::parseInt(value);
            if (!v || *v != 0)
                io::fail(path, "segments on several layers (" + key + " = " + value +
                                   ") overlap; export the segmentation as a label map in Slicer first");
        }
    }
    std::vector<LabelEntry> out;
    for (auto& [n, e] : segs) {
        if (!haveValue[n]) e.value = n + 1;
        out.push_back(e);
    }
    return out;
}

std::vector<std::string> tablesBeside(const std::string& path) {
    std::string base = fs::path(path).filename().string();
    std::vector<std::string> stems{base};
    for (const char* ext : {".gz", ".nii", ".nrrd", ".nhdr", ".mha", ".mhd", ".seg"}) {
        if (io::endsWith(base, ext)) {
            base = base.substr(0, base.size() - std::string(ext).size());
            stems.push_back(base);
        }
    }
    std::vector<std::string> out;
    const std::string dir = io::parentDir(path);
    for (const std::string& s : stems)
        for (const char* ext : {".txt", ".lut", ".label", ".ctbl"}) {
            const std::string p = io::joinPath(dir, s + ext);
            std::error_code ec;
            if (fs::is_regular_file(p, ec) && std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
        }
    return out;
}

} // namespace

std::vector<LabelEntry> readLabelTable(const std::string& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) io::fail(path, "label table not found");
    const auto size = fs::file_size(path, ec);
    if (ec) io::fail(path, "cannot read the label table");
    if (size > (std::uintmax_t(64) << 20)) io::fail(path, "a label table larger than 64 MiB is not one");
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() != size) io::fail(path, "cannot read the label table");
    if (looksBinary(bytes)) {
        if (bytes.size() == 768) return readMricronLut(path);
        io::fail(path, "binary, and not an MRIcron colour table (768 bytes; this file has " + std::to_string(size) + ")");
    }
    std::vector<LabelEntry> out;
    std::map<int, int> seen;
    std::istringstream lines(bytes);
    std::string line;
    for (int n = 1; std::getline(lines, line); ++n) {
        auto e = parseTableLine(path, n, line);
        if (!e) continue;
        if (auto [it, fresh] = seen.emplace(e->value, n); !fresh)
            io::fail(lineRef(path, n), "label " + std::to_string(e->value) + " is listed twice (first on line " +
                                           std::to_string(it->second) + ")");
        out.push_back(std::move(*e));
    }
    if (out.empty()) io::fail(path, "holds no labels");
    return out;
}

namespace {

// Names and colours: the .seg.nrrd's segments, then the tables (later ones fill what is still
// missing: a SEG's names and colours come first), then "Label N" and the palette.
void nameLabels(LabelMap& m, const std::string& path, const LabelLoadOptions& options) {
    std::vector<std::vector<LabelEntry>> tables;
    if (io::endsWith(path, ".seg.nrrd")) tables.push_back(readSegNrrdSegments(path));
    const std::vector<std::string> files = options.tables.empty() ? tablesBeside(path) : options.tables;
    for (const std::string& t : files) {
        tables.push_back(readLabelTable(t));
        m.notes.push_back("label names/colours from " + t);
    }
    std::size_t unnamed = 0;
    for (std::size_t e = 1; e < m.entries.size(); ++e) {
        LabelEntry& le = m.entries[e];
        for (const auto& t : tables)
            for (const LabelEntry& te : t) {
                if (te.value != le.value) continue;
                if (le.name.empty() && !te.name.empty()) le.name = te.name;
                if (le.color.r < 0 && te.color.r >= 0) le.color = te.color;
            }
        if (le.name.empty()) {
            le.name = "Label " + std::to_string(le.value);
            ++unnamed;
        }
        if (le.color.r < 0) le.color = paletteColor(le.value);
    }
    if (unnamed) m.notes.push_back(std::to_string(unnamed) + " labels have no name in a table");
}

} // namespace

LabelMap loadLabelMap(const std::string& path, const LabelLoadOptions& options) {
    if (io::isDicomSeg(path)) {
        LabelMap m = io::loadDicomSeg(path, options);
        nameLabels(m, path, options);
        return m;
    }
    LoadOptions lo;
    lo.progress = options.progress;
    VolumeInfo info;
    const Volume v = loadVolume(path, lo, &info);
    LabelMap m;
    m.path = path;
    m.dims = v.dims();
    m.spacing = info.spacing;
    m.direction = info.direction;
    m.origin = info.origin;
    const std::size_t n = v.voxelCount();
    // Values to dense indices: first the set of values, then the mapping.
    std::vector<std::uint32_t> count(65536, 0);
    std::vector<std::uint16_t> raw(n);
    for (int k = 0, p = 0; k < m.dims.z; ++k)
        for (int j = 0; j < m.dims.y; ++j)
            for (int i = 0; i < m.dims.x; ++i, ++p) {
                const double x = v.value(i, j, k);
                if (!(x >= 0 && x <= 65535 && x == std::floor(x))) {
                    std::ostringstream s;
                    s << "not a label map: voxel (" << i << ", " << j << ", " << k << ") holds " << x
                      << "; labels are whole numbers 0..65535";
                    io::fail(path, s.str());
                }
                raw[std::size_t(p)] = std::uint16_t(x);
                ++count[raw[std::size_t(p)]];
            }
    std::vector<std::uint16_t> dense(65536, 0);
    m.entries.push_back({0, "(none)", {0, 0, 0}});
    m.voxelCounts.push_back(count[0]);
    for (int val = 1; val < 65536; ++val) {
        if (!count[std::size_t(val)]) continue;
        if (int(m.entries.size()) >= kMaxLabels)
            io::fail(path, "holds more than " + std::to_string(kMaxLabels - 1) + " distinct labels");
        dense[std::size_t(val)] = std::uint16_t(m.entries.size());
        m.entries.push_back({val, "", kNoColor});
        m.voxelCounts.push_back(count[std::size_t(val)]);
    }
    m.voxels.resize(n);
    for (std::size_t p = 0; p < n; ++p) m.voxels[p] = dense[raw[p]];
    nameLabels(m, path, options);
    return m;
}

void checkLabelGrid(const LabelMap& labels, const Volume& scan) {
    auto str = [](glm::dvec3 v) {
        std::ostringstream s;
        s << v.x << " x " << v.y << " x " << v.z;
        return s.str();
    };
    const std::string& p = labels.path;
    const std::string scanName = "the scan's" + (scan.source.empty() ? std::string() : " (" + scan.source + ")");
    if (labels.dims != scan.dims())
        io::fail(p, "the label map's grid is " + str(glm::dvec3(labels.dims)) + " voxels, " + scanName + " " +
                        str(glm::dvec3(scan.dims())) + " (a downsampled load does not fit either); a label map must lie "
                        "on the scan's grid");
    const glm::dvec3 sp = scan.spacing();
    for (int a = 0; a < 3; ++a)
        if (std::fabs(labels.spacing[a] - sp[a]) > 1e-4 * std::max(1.0, sp[a]))
            io::fail(p, "the label map's spacing is " + str(labels.spacing) + " mm, " + scanName + " " + str(sp) + " mm");
    for (int c = 0; c < 3; ++c)
        if (glm::length(labels.direction[c] - scan.direction()[c]) > 1e-3)
            io::fail(p, "the label map's axes point " + orientationCode(labels.direction) + ", " + scanName + " " +
                            orientationCode(scan.direction()) + " (the direction matrices differ)");
    if (glm::length(labels.origin - scan.origin) > 1e-2 * std::max(1.0, glm::length(sp)))
        io::fail(p, "the label map's origin is (" + str(labels.origin) + ") mm, " + scanName + " (" + str(scan.origin) +
                        ") mm; the grids are shifted");
}

LabelMap conformLabelGrid(LabelMap m, const Volume& scan) {
    try {
        checkLabelGrid(m, scan);
        return m;
    } catch (const InputError&) {
        // An axis permutation or flip of the same grid? For each scan axis a: the label axis b
        // along +-d_a with the same size and spacing, and an origin that puts voxel 0 on voxel 0
        // (or on the last one, flipped).
        const glm::ivec3 n = scan.dims();
        const glm::dvec3 sp = scan.spacing();
        const glm::dmat3 d = scan.direction();
        int axisOf[3] = {-1, -1, -1};
        int sign[3] = {1, 1, 1};
        bool ok = true;
        for (int a = 0; a < 3 && ok; ++a) {
            for (int b = 0; b < 3; ++b) {
                const double c = glm::dot(m.direction[b], d[a]);
                if (std::fabs(std::fabs(c) - 1) > 1e-4 || m.dims[b] != n[a] || std::fabs(m.spacing[b] - sp[a]) > 1e-4 * sp[a])
                    continue;
                const int s = c > 0 ? 1 : -1;
                const double k = glm::dot(scan.origin - m.origin, d[a]) / sp[a];
                if ((s > 0 && std::fabs(k) < 1e-3) || (s < 0 && std::fabs(k + (n[a] - 1)) < 1e-3)) {
                    axisOf[a] = b;
                    sign[a] = s;
                }
            }
            ok = axisOf[a] >= 0;
        }
        if (!ok || axisOf[0] == axisOf[1] || axisOf[1] == axisOf[2] || axisOf[0] == axisOf[2]) throw;
        std::vector<std::uint16_t> out(m.voxels.size());
        for (int k = 0; k < n.z; ++k)
            for (int j = 0; j < n.y; ++j)
                for (int i = 0; i < n.x; ++i) {
                    const int idx[3] = {i, j, k};
                    int src[3];
                    for (int a = 0; a < 3; ++a) src[axisOf[a]] = sign[a] > 0 ? idx[a] : n[a] - 1 - idx[a];
                    out[std::size_t(i) + std::size_t(n.x) * (std::size_t(j) + std::size_t(n.y) * k)] = m.voxels[m.index(src[0], src[1], src[2])];
                }
        m.voxels = std::move(out);
        m.notes.push_back("stored as " + orientationCode(m.direction) + ", reindexed onto the scan's grid (" +
                          orientationCode(d) + "); no value was interpolated");
        m.dims = n;
        m.spacing = sp;
        m.direction = d;
        m.origin = scan.origin;
        return m;
    }
}

} // namespace halo
