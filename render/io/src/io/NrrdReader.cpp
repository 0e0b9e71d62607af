// NRRD (teem's format): attached .nrrd and detached .nhdr headers; raw and gzip encodings;
// data file as one name, a LIST, or a printf-style pattern with a range.
// Length: parseNrrd reads the header's fields in one pass, one branch a field in the order of the
// NRRD specification (teem.sourceforge.net/nrrd/format.html); split up, the fields would be
// scattered over functions that share all of the parser's state.
#include "io/IoCommon.h"
#include "io/TextHeader.h"

#include <cmath>

namespace halo::io {

namespace {

std::optional<SampleType> nrrdType(const std::string& t) {
    static const std::pair<const char*, SampleType> names[] = {
        {"signed char", SampleType::Int8}, {"int8", SampleType::Int8}, {"int8_t", SampleType::Int8},
        {"uchar", SampleType::UInt8}, {"unsigned char", SampleType::UInt8}, {"uint8", SampleType::UInt8},
        {"uint8_t", SampleType::UInt8},
        {"short", SampleType::Int16}, {"short int", SampleType::Int16}, {"signed short", SampleType::Int16},
        {"signed short int", SampleType::Int16}, {"int16", SampleType::Int16}, {"int16_t", SampleType::Int16},
        {"ushort", SampleType::UInt16}, {"unsigned short", SampleType::UInt16},
        {"unsigned short int", SampleType::UInt16}, {"uint16", SampleType::UInt16},
        {"uint16_t", SampleType::UInt16},
        {"int", SampleType::Int32}, {"signed int", SampleType::Int32}, {"int32", SampleType::Int32},
        {"int32_t", SampleType::Int32},
        {"uint", SampleType::UInt32}, {"unsigned int", SampleType::UInt32}, {"uint32", SampleType::UInt32},
        {"uint32_t", SampleType::UInt32},
        {"longlong", SampleType::Int64}, {"long long", SampleType::Int64}, {"long long int", SampleType::Int64},
        {"signed long long", SampleType::Int64}, {"signed long long int", SampleType::Int64},
        {"int64", SampleType::Int64}, {"int64_t", SampleType::Int64},
        {"ulonglong", SampleType::UInt64}, {"unsigned long long", SampleType::UInt64},
        {"unsigned long long int", SampleType::UInt64}, {"uint64", SampleType::UInt64},
        {"uint64_t", SampleType::UInt64},
        {"float", SampleType::Float32}, {"double", SampleType::Float64},
    };
    const std::string l = lower(t);
    for (const auto& [n, s] : names)
        if (l == n) return s;
    return std::nullopt;
}

/// "(1.5,0,-2)" or "none". nullopt for none.
std::optional<glm::dvec3> parseVector(const std::string& file, const std::string& what, const std::string& s) {
    const std::string t = trim(s);
    if (t == "none") return std::nullopt;
    if (t.size() < 2 || t.front() != '(' || t.back() != ')') fail(file, what + ": '" + t + "' is not a (x,y,z) vector");
    std::string inner = t.substr(1, t.size() - 2);
    for (char& c : inner)
        if (c == ',') c = ' ';
    const auto v = parseNumbers(file, what, inner, 3);
    if (splitWords(inner).size() != 3) fail(file, what + ": '" + t + "' must have 3 components");
    return glm::dvec3(v[0], v[1], v[2]);
}

/// Splits "(a,b,c) none (d,e,f)" into its vectors.
std::vector<std::string> splitVectors(const std::string& s) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
        if (i >= s.size()) break;
        std::size_t j = i;
        if (s[i] == '(') {
            j = s.find(')', i);
            j = j == std::string::npos ? s.size() : j + 1;
        } else {
            while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
        }
        out.push_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

/// Expands a pattern with one %d (optionally %0Nd / %Nd / %i / %u); "%%" is a percent sign.
/// Never passes the header's text to printf.
std::string expandPattern(const std::string& file, const std::string& fmt, std::int64_t v) {
    std::string out;
    int conversions = 0;
    for (std::size_t i = 0; i < fmt.size(); ++i) {
        if (fmt[i] != '%') {
            out += fmt[i];
            continue;
        }
        if (i + 1 < fmt.size() && fmt[i + 1] == '%') {
            out += '%';
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        bool zero = false;
        if (j < fmt.size() && fmt[j] == '0') zero = true, ++j;
        int width = 0;
        while (j < fmt.size() && std::isdigit(static_cast<unsigned char>(fmt[j])) && width < 100)
            width = width * 10 + (fmt[j] - '0'), ++j;
        if (j >= fmt.size() || (fmt[j] != 'd' && fmt[j] != 'i' && fmt[j] != 'u') || width >= 100)
            fail(file, "data file pattern '" + fmt + "' may only hold %d-style conversions");
        std::string num = std::to_string(v < 0 ? -v : v);
        while (static_cast<int>(num.size()) + (v < 0 ? 1 : 0) < width) num = (zero ? "0" : " ") + num;
        if (v < 0) num = "-" + num;
        out += num;
        ++conversions;
        i = j;
    }
    if (conversions != 1) fail(file, "data file pattern '" + fmt + "' must hold exactly one %d");
    return out;
}

} // namespace

Parsed parseNrrd(const std::string& path, const LoadOptions&) {
    TextHeader h = readTextHeader(path, TextHeader::Style::Nrrd);
    const std::string& lines0 = h.firstLine;
    if (lines0.size() < 8 || lines0.compare(0, 7, "NRRD000") != 0 || !std::isdigit(static_cast<unsigned char>(lines0[7])))
        fail(path, "not a NRRD file (no NRRD000x magic)");

    Parsed p;
    p.info.path = path;
    p.info.format = "NRRD";
    p.spec.file = path;

    auto get = [&](std::initializer_list<const char*> keys) -> std::optional<std::string> {
        for (const char* k : keys)
            if (auto v = h.get(k)) return v;
        return std::nullopt;
    };

    const auto dimS = get({"dimension"});
    if (!dimS) fail(path, "NRRD header lacks the 'dimension' field");
    const auto dimV = parseInt(*dimS);
    if (!dimV || *dimV < 1 || *dimV > 16) fail(path, "dimension '" + *dimS + "' must be 1..16");
    const int dim = static_cast<int>(*dimV);

    const auto typeS = get({"type"});
    if (!typeS) fail(path, "NRRD header lacks the 'type' field");
    const auto st = nrrdType(*typeS);
    if (!st) fail(path, "unsupported NRRD type '" + *typeS + "'");
    p.spec.sample = *st;

    const auto sizesS = get({"sizes"});
    if (!sizesS) fail(path, "NRRD header lacks the 'sizes' field");
    const auto sizeWords = splitWords(*sizesS);
    if (static_cast<int>(sizeWords.size()) != dim)
        fail(path, "'sizes' has " + std::to_string(sizeWords.size()) + " entries for dimension " + std::to_string(dim));
    std::vector<std::int64_t> sizes;
    for (const auto& w : sizeWords) {
        const auto v = parseInt(w);
        if (!v || *v < 1) fail(path, "size '" + w + "' must be a positive integer");
        sizes.push_back(*v);
    }

    // Space and per-axis geometry.
    glm::dmat3 toLps(1.0);
    bool anatomical = false;
    if (auto sp = get({"space"})) {
        std::string s = lower(trim(*sp));
        if (s.size() > 5 && s.compare(s.size() - 5, 5, "-time") == 0) s.resize(s.size() - 5);
        if (s == "left-posterior-superior" || s == "lps") anatomical = true;
        else if (s == "right-anterior-superior" || s == "ras") anatomical = true, toLps = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
        else if (s == "left-anterior-superior" || s == "las") anatomical = true, toLps = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
        else if (s == "scanner-xyz" || s == "3d-right-handed")
            p.info.notes.push_back("NRRD space '" + trim(*sp) + "' has no anatomical meaning; taken as LPS");
        else if (s == "3d-left-handed") {
            // A left-handed frame cannot be LPS (right-handed) without a mirror: its third axis is
            // taken as inferior (L, P, I), which puts the shared quarter head's face upright.
            toLps = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1));
            p.info.notes.push_back("NRRD space '" + trim(*sp) + "' has no anatomical meaning; taken as left, posterior, "
                                   "inferior (left-handed, as the space says); set the orientation if that is wrong");
        }
        else
            fail(path, "unsupported NRRD space '" + trim(*sp) + "'");
    } else if (auto sd = get({"space dimension"})) {
        if (trim(*sd) != "3") fail(path, "space dimension '" + *sd + "' is not supported (only 3)");
    }

    std::vector<std::optional<glm::dvec3>> dirs(dim);
    bool haveDirs = false;
    if (auto sdir = get({"space directions"})) {
        const auto parts = splitVectors(*sdir);
        if (static_cast<int>(parts.size()) != dim)
            fail(path, "'space directions' has " + std::to_string(parts.size()) + " entries for dimension " + std::to_string(dim));
        for (int a = 0; a < dim; ++a) {
            dirs[a] = parseVector(path, "space directions", parts[a]);
            if (dirs[a]) dirs[a] = toLps * *dirs[a];
        }
        haveDirs = true;
    }
    std::vector<double> spacings(dim, std::nan(""));
    bool haveSpacings = false;
    if (auto sps = get({"spacings"})) {
        const auto w = splitWords(*sps);
        if (static_cast<int>(w.size()) != dim)
            fail(path, "'spacings' has " + std::to_string(w.size()) + " entries for dimension " + std::to_string(dim));
        for (int a = 0; a < dim; ++a) {
            const auto v = parseDouble(w[a]);
            if (!v) fail(path, "spacing '" + w[a] + "' is not a number");
            spacings[a] = *v;
        }
        haveSpacings = true;
    }

    // A colour NRRD: a first, non-spatial axis of 3 or 4 components whose kind says colour.
    std::vector<std::string> kinds;
    if (auto k = get({"kinds"})) kinds = splitWords(lower(*k));
    const bool colorAxis = dim == 4 && !kinds.empty() && (sizes[0] == 3 || sizes[0] == 4) &&
                           (kinds[0] == "rgb-color" || kinds[0] == "rgba-color" || kinds[0] == "3-color" ||
                            kinds[0] == "4-color") && (!haveDirs || !dirs[0].has_value());
    if (colorAxis) p.spec.components = static_cast<int>(sizes[0]);
    // Keep the spatial axes; non-spatial axes ("none" direction, or beyond the third) must be 1.
    std::vector<int> axes;
    for (int a = colorAxis ? 1 : 0; a < dim; ++a) {
        const bool spatial = haveDirs ? dirs[a].has_value() : a < (colorAxis ? 4 : 3);
        if (spatial) {
            axes.push_back(a);
        } else if (sizes[a] != 1) {
            fail(path, "axis " + std::to_string(a) + " of size " + std::to_string(sizes[a]) +
                           " is not spatial (multi-component or time series data is not supported; a colour "
                           "volume has its 3 or 4 components on the first axis, of kind RGB-color or RGBA-color)");
        }
    }
    if (axes.size() > 3) fail(path, "more than 3 spatial axes");
    if (axes.empty()) fail(path, "no spatial axis");

    glm::ivec3 dims(1);
    glm::dvec3 spacing(1.0);
    glm::dmat3 m(1.0);
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const int a = axes[i];
        dims[static_cast<int>(i)] = static_cast<int>(std::min<std::int64_t>(sizes[a], 1LL << 31));
        if (sizes[a] > std::numeric_limits<int>::max())
            fail(path, "size " + std::to_string(sizes[a]) + " is too large");
        if (haveDirs) {
            m[static_cast<int>(i)] = *dirs[a];
        } else if (haveSpacings) {
            spacing[static_cast<int>(i)] = spacings[a];
        }
    }
    checkedVoxelCount(path, dims.x, dims.y, dims.z, voxelBytes(p.spec));
    if (haveDirs) {
        // Complete missing axes (2D images) with a perpendicular unit vector.
        if (axes.size() == 1) m[1] = glm::dvec3(0, 1, 0), m[2] = glm::dvec3(0, 0, 1);
        if (axes.size() <= 2) {
            const glm::dvec3 c = glm::cross(m[0], m[1]);
            m[2] = glm::length(c) > 0 ? glm::normalize(c) : glm::dvec3(0, 0, 1);
        }
        glm::dvec3 len;
        p.info.direction = normalizedAxes(path, m, &len);
        for (std::size_t i = 0; i < axes.size(); ++i) spacing[static_cast<int>(i)] = len[static_cast<int>(i)];
        // Only an anatomical space gives the directions patient meaning (scanner-xyz does not).
        p.info.orientationKnown = anatomical;
    } else {
        p.info.direction = toLps;  // the space's frame (identity but for a left-handed space)
        if (!haveSpacings) p.info.notes.push_back("no spacings in the header; 1 mm assumed");
    }
    checkSpacing(path, spacing);
    p.info.dims = dims;
    p.info.spacing = spacing;
    p.spec.dims = dims;
    if (auto so = get({"space origin"})) {
        if (auto o = parseVector(path, "space origin", *so)) p.info.origin = toLps * *o;
    }

    // Encoding and byte order.
    const auto encS = get({"encoding"});
    if (!encS) fail(path, "NRRD header lacks the 'encoding' field");
    const std::string enc = lower(trim(*encS));
    Encoding encoding;
    if (enc == "raw") encoding = Encoding::Raw;
    else if (enc == "gzip" || enc == "gz") encoding = Encoding::Zlib;
    else fail(path, "NRRD encoding '" + trim(*encS) + "' is not supported (use raw or gzip)");
    p.info.format += encoding == Encoding::Zlib ? " (gzip)" : " (raw)";
    if (sampleSize(p.spec.sample) > 1) {
        const auto e = get({"endian"});
        if (!e) fail(path, "NRRD header lacks 'endian' for a multi-byte type");
        const std::string el = lower(trim(*e));
        if (el == "big") p.spec.bigEndian = true;
        else if (el != "little") fail(path, "endian '" + *e + "' must be little or big");
    }

    std::int64_t lineSkip = 0, byteSkip = 0;
    if (auto ls = get({"line skip", "lineskip"})) {
        const auto v = parseInt(*ls);
        if (!v || *v < 0 || *v > (1 << 30)) fail(path, "line skip '" + *ls + "' must be a non-negative integer");
        lineSkip = *v;
    }
    if (auto bs = get({"byte skip", "byteskip"})) {
        const auto v = parseInt(*bs);
        if (!v || *v < -1) fail(path, "byte skip '" + *bs + "' must be -1 or a non-negative integer");
        byteSkip = *v;
        if (byteSkip == -1 && encoding != Encoding::Raw) fail(path, "byte skip -1 needs raw encoding");
    }

    // Data files.
    std::vector<std::string> files;
    const std::string dir = parentDir(path);
    bool attached = false;
    if (auto df = get({"data file", "datafile"})) {
        const std::string v = trim(*df);
        const auto w = splitWords(v);
        if (!w.empty() && w[0] == "LIST") {
            for (const auto& l : h.trailing) {
                const std::string t = trim(l);
                if (!t.empty()) files.push_back(joinPath(dir, t));
            }
            if (files.empty()) fail(path, "'data file: LIST' is followed by no file names");
            p.info.format += ", detached (list of " + std::to_string(files.size()) + " files)";
        } else if (w.size() >= 4 && w[0].find('%') != std::string::npos) {
            const auto mn = parseInt(w[1]), mx = parseInt(w[2]), step = parseInt(w[3]);
            if (!mn || !mx || !step) fail(path, "data file pattern '" + v + "' needs integer min, max and step");
            if (*step == 0 || (*mx - *mn) / *step < 0)
                fail(path, "data file pattern '" + v + "': step " + std::to_string(*step) + " does not go from min to max");
            const std::int64_t count = (*mx - *mn) / *step + 1;
            if (count > 1000000) fail(path, "data file pattern '" + v + "' names more than a million files");
            for (std::int64_t i = 0; i < count; ++i) files.push_back(joinPath(dir, expandPattern(path, w[0], *mn + i * *step)));
            p.info.format += ", detached (" + std::to_string(count) + " files by pattern)";
        } else {
            if (v.empty()) fail(path, "empty 'data file'");
            files.push_back(joinPath(dir, v));
            p.info.format += ", detached";
        }
    } else {
        if (!h.blankLineEnded) fail(path, "NRRD header has no 'data file' and no blank line before attached data");
        attached = true;
        files.push_back(path);
    }

    for (const auto& f : files) {
        DataPiece piece;
        piece.path = f;
        piece.encoding = encoding;
        std::uint64_t off = attached ? h.dataOffset : 0;
        if (lineSkip > 0) off = offsetAfterLines(path, f, off, static_cast<std::uint64_t>(lineSkip));
        piece.fileOffset = off;
        if (byteSkip == -1) piece.fromEnd = true;
        else if (encoding == Encoding::Raw) piece.fileOffset += static_cast<std::uint64_t>(byteSkip);
        else piece.skip = static_cast<std::uint64_t>(byteSkip);
        p.spec.pieces.push_back(piece);
    }
    distributeBytes(p.spec);
    validateSpec(p.spec);
    fillTypeInfo(p);
    return p;
}

} // namespace halo::io
