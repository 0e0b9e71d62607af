// NRRD (teem's format): attached .nrrd and detached .nhdr headers; raw and gzip encodings;
// data file as one name, a LIST, or a printf-style pattern with a range.
// The header's fields are read by a table of handlers in the order of the NRRD specification
// (teem.sourceforge.net/nrrd/format.html), each into NrrdFields; the axes and the data pieces are
// then made from what the fields said.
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

// What the header's fields said, filled by the handlers of kAxisFields and kDataFields.
struct NrrdFields {
    std::string path;
    const TextHeader* header = nullptr;
    int dim = 0;
    std::vector<std::int64_t> sizes;
    glm::dmat3 toLps{1.0};
    bool anatomical = false, haveSpace = false;
    std::vector<std::optional<glm::dvec3>> dirs;
    bool haveDirs = false;
    std::vector<double> spacings;
    bool haveSpacings = false;
    std::vector<std::string> kinds;
    Encoding encoding = Encoding::Raw;
    std::int64_t lineSkip = 0, byteSkip = 0;
    std::vector<std::string> files;
    bool attached = false;
};

/// One field: its spellings, whether a header must have it, and what it does to the fields and
/// the parse. `read` is called in table order with the field's value, or without one when the
/// header lacks an optional field (so a field whose need depends on others can say so).
struct NrrdField {
    std::vector<const char*> keys;
    bool required;
    void (*read)(NrrdFields& f, Parsed& p, const std::optional<std::string>& value);
};

void readFields(const std::vector<NrrdField>& table, const TextHeader& h, NrrdFields& f, Parsed& p) {
    for (const auto& field : table) {
        std::optional<std::string> v;
        for (const char* k : field.keys)
            if ((v = h.get(k))) break;
        if (!v && field.required) fail(f.path, std::string("NRRD header lacks the '") + field.keys[0] + "' field");
        field.read(f, p, v);
    }
}

std::string countMismatch(const char* field, std::size_t n, int dim) {
    return std::string("'") + field + "' has " + std::to_string(n) + " entries for dimension " + std::to_string(dim);
}

void readDimension(NrrdFields& f, Parsed&, const std::optional<std::string>& v) {
    const auto d = parseInt(*v);
    if (!d || *d < 1 || *d > 16) fail(f.path, "dimension '" + *v + "' must be 1..16");
    f.dim = static_cast<int>(*d);
}

void readType(NrrdFields& f, Parsed& p, const std::optional<std::string>& v) {
    const auto st = nrrdType(*v);
    if (!st) fail(f.path, "unsupported NRRD type '" + *v + "'");
    p.spec.sample = *st;
}

void readSizes(NrrdFields& f, Parsed&, const std::optional<std::string>& v) {
    const auto words = splitWords(*v);
    if (static_cast<int>(words.size()) != f.dim) fail(f.path, countMismatch("sizes", words.size(), f.dim));
    for (const auto& w : words) {
        const auto n = parseInt(w);
        if (!n || *n < 1) fail(f.path, "size '" + w + "' must be a positive integer");
        f.sizes.push_back(*n);
    }
}

void readSpace(NrrdFields& f, Parsed& p, const std::optional<std::string>& v) {
    if (!v) return;
    f.haveSpace = true;
    const std::string given = trim(*v);
    std::string s = lower(given);
    if (s.size() > 5 && s.compare(s.size() - 5, 5, "-time") == 0) s.resize(s.size() - 5);
    if (s == "left-posterior-superior" || s == "lps") f.anatomical = true;
    else if (s == "right-anterior-superior" || s == "ras") f.anatomical = true, f.toLps = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
    else if (s == "left-anterior-superior" || s == "las") f.anatomical = true, f.toLps = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
    else if (s == "scanner-xyz" || s == "3d-right-handed")
        p.info.notes.push_back("NRRD space '" + given + "' has no anatomical meaning; taken as LPS");
    else if (s == "3d-left-handed") {
        // A left-handed frame cannot be LPS (right-handed) without a mirror: its third axis is
        // taken as inferior (L, P, I), which puts the shared quarter head's face upright.
        f.toLps = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1));
        p.info.notes.push_back("NRRD space '" + given + "' has no anatomical meaning; taken as left, posterior, "
                               "inferior (left-handed, as the space says); set the orientation if that is wrong");
    } else
        fail(f.path, "unsupported NRRD space '" + given + "'");
}

void readSpaceDimension(NrrdFields& f, Parsed&, const std::optional<std::string>& v) {
    // Read only without a 'space', which implies its dimension.
    if (v && !f.haveSpace && trim(*v) != "3") fail(f.path, "space dimension '" + *v + "' is not supported (only 3)");
}

void readSpaceDirections(NrrdFields& f, Parsed&, const std::optional<std::string>& v) {
    f.dirs.assign(f.dim, std::nullopt);
    if (!v) return;
    const auto parts = splitVectors(*v);
    if (static_cast<int>(parts.size()) != f.dim) fail(f.path, countMismatch("space directions", parts.size(), f.dim));
    for (int a = 0; a < f.dim; ++a) {
        f.dirs[a] = parseVector(f.path, "space directions", parts[a]);
        if (f.dirs[a]) f.dirs[a] = f.toLps * *f.dirs[a];
    }
    f.haveDirs = true;
}

void readSpacings(NrrdFields& f, Parsed&, const std::optional<std::string>& v) {
    f.spacings.assign(f.dim, std::nan(""));
    if (!v) return;
    const auto w = splitWords(*v);
    if (static_cast<int>(w.size()) != f.dim) fail(f.path, countMismatch("spacings", w.size(), f.dim));
    for (int a = 0; a < f.dim; ++a) {
        const auto d = parseDouble(w[a]);
        if (!d) fail(f.path, "spacing '" + w[a] + "' is not a number");
        f.spacings[a] = *d;
    }
    f.haveSpacings = true;
}

void readKinds(NrrdFields& f, Parsed&, const std::optional<std::string>& v) {
    if (v) f.kinds = splitWords(lower(*v));
}

// The fields that decide the volume's grid, in the specification's order.
const std::vector<NrrdField> kAxisFields = {
    {{"dimension"}, true, readDimension},
    {{"type"}, true, readType},
    {{"sizes"}, true, readSizes},
    {{"space"}, false, readSpace},
    {{"space dimension"}, false, readSpaceDimension},
    {{"space directions"}, false, readSpaceDirections},
    {{"spacings"}, false, readSpacings},
    {{"kinds"}, false, readKinds},
};

/// The index axes that are spatial (their header axes; a colour NRRD's first axis of 3 or 4
/// components, whose kind says colour, becomes the voxel's components). Non-spatial axes ("none"
/// direction, or beyond the third) must have size 1.
std::vector<int> spatialAxes(const NrrdFields& f, Parsed& p) {
    const auto& k = f.kinds;
    const bool colorAxis = f.dim == 4 && !k.empty() && (f.sizes[0] == 3 || f.sizes[0] == 4) &&
                           (k[0] == "rgb-color" || k[0] == "rgba-color" || k[0] == "3-color" || k[0] == "4-color") &&
                           (!f.haveDirs || !f.dirs[0].has_value());
    if (colorAxis) p.spec.components = static_cast<int>(f.sizes[0]);
    std::vector<int> axes;
    for (int a = colorAxis ? 1 : 0; a < f.dim; ++a) {
        const bool spatial = f.haveDirs ? f.dirs[a].has_value() : a < (colorAxis ? 4 : 3);
        if (spatial) {
            axes.push_back(a);
        } else if (f.sizes[a] != 1) {
            fail(f.path, "axis " + std::to_string(a) + " of size " + std::to_string(f.sizes[a]) +
                             " is not spatial (multi-component or time series data is not supported; a colour "
                             "volume has its 3 or 4 components on the first axis, of kind RGB-color or RGBA-color)");
        }
    }
    if (axes.size() > 3) fail(f.path, "more than 3 spatial axes");
    if (axes.empty()) fail(f.path, "no spatial axis");
    return axes;
}

/// Dimensions, spacing and direction of the volume from its spatial axes.
void setGeometry(const NrrdFields& f, Parsed& p) {
    const std::vector<int> axes = spatialAxes(f, p);
    glm::ivec3 dims(1);
    glm::dvec3 spacing(1.0);
    glm::dmat3 m(1.0);
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const int a = axes[i];
        dims[static_cast<int>(i)] = static_cast<int>(std::min<std::int64_t>(f.sizes[a], 1LL << 31));
        if (f.sizes[a] > std::numeric_limits<int>::max())
            fail(f.path, "size " + std::to_string(f.sizes[a]) + " is too large");
        if (f.haveDirs) m[static_cast<int>(i)] = *f.dirs[a];
        else if (f.haveSpacings) spacing[static_cast<int>(i)] = f.spacings[a];
    }
    checkedVoxelCount(f.path, dims.x, dims.y, dims.z, voxelBytes(p.spec));
    if (f.haveDirs) {
        // Complete missing axes (2D images) with a perpendicular unit vector.
        if (axes.size() == 1) m[1] = glm::dvec3(0, 1, 0), m[2] = glm::dvec3(0, 0, 1);
        if (axes.size() <= 2) {
            const glm::dvec3 c = glm::cross(m[0], m[1]);
            m[2] = glm::length(c) > 0 ? glm::normalize(c) : glm::dvec3(0, 0, 1);
        }
        glm::dvec3 len;
        p.info.direction = normalizedAxes(f.path, m, &len);
        for (std::size_t i = 0; i < axes.size(); ++i) spacing[static_cast<int>(i)] = len[static_cast<int>(i)];
        // Only an anatomical space gives the directions patient meaning (scanner-xyz does not).
        p.info.orientationKnown = f.anatomical;
    } else {
        p.info.direction = f.toLps;  // the space's frame (identity but for a left-handed space)
        if (!f.haveSpacings) p.info.notes.push_back("no spacings in the header; 1 mm assumed");
    }
    checkSpacing(f.path, spacing);
    p.info.dims = dims;
    p.info.spacing = spacing;
    p.spec.dims = dims;
}

void readOrigin(NrrdFields& f, Parsed& p, const std::optional<std::string>& v) {
    if (!v) return;
    if (auto o = parseVector(f.path, "space origin", *v)) p.info.origin = f.toLps * *o;
}

void readEncoding(NrrdFields& f, Parsed& p, const std::optional<std::string>& v) {
    const std::string enc = lower(trim(*v));
    if (enc == "raw") f.encoding = Encoding::Raw;
    else if (enc == "gzip" || enc == "gz") f.encoding = Encoding::Zlib;
    else fail(f.path, "NRRD encoding '" + trim(*v) + "' is not supported (use raw or gzip)");
    p.info.format += f.encoding == Encoding::Zlib ? " (gzip)" : " (raw)";
}

void readEndian(NrrdFields& f, Parsed& p, const std::optional<std::string>& v) {
    if (sampleSize(p.spec.sample) == 1) return;  // single bytes have no order
    if (!v) fail(f.path, "NRRD header lacks 'endian' for a multi-byte type");
    const std::string e = lower(trim(*v));
    if (e == "big") p.spec.bigEndian = true;
    else if (e != "little") fail(f.path, "endian '" + *v + "' must be little or big");
}

void readLineSkip(NrrdFields& f, Parsed&, const std::optional<std::string>& v) {
    if (!v) return;
    const auto n = parseInt(*v);
    if (!n || *n < 0 || *n > (1 << 30)) fail(f.path, "line skip '" + *v + "' must be a non-negative integer");
    f.lineSkip = *n;
}

void readByteSkip(NrrdFields& f, Parsed&, const std::optional<std::string>& v) {
    if (!v) return;
    const auto n = parseInt(*v);
    if (!n || *n < -1) fail(f.path, "byte skip '" + *v + "' must be -1 or a non-negative integer");
    f.byteSkip = *n;
    if (f.byteSkip == -1 && f.encoding != Encoding::Raw) fail(f.path, "byte skip -1 needs raw encoding");
}

/// 'data file': one name, LIST (the names follow the header), or "pattern min max step";
/// without it the data are attached after the header's blank line.
void readDataFile(NrrdFields& f, Parsed& p, const std::optional<std::string>& df) {
    const TextHeader& h = *f.header;
    const std::string dir = parentDir(f.path);
    if (!df) {
        if (!h.blankLineEnded) fail(f.path, "NRRD header has no 'data file' and no blank line before attached data");
        f.attached = true;
        f.files.push_back(f.path);
        return;
    }
    const std::string v = trim(*df);
    const auto w = splitWords(v);
    if (!w.empty() && w[0] == "LIST") {
        for (const auto& l : h.trailing) {
            const std::string t = trim(l);
            if (!t.empty()) f.files.push_back(joinPath(dir, t));
        }
        if (f.files.empty()) fail(f.path, "'data file: LIST' is followed by no file names");
        p.info.format += ", detached (list of " + std::to_string(f.files.size()) + " files)";
    } else if (w.size() >= 4 && w[0].find('%') != std::string::npos) {
        const auto mn = parseInt(w[1]), mx = parseInt(w[2]), step = parseInt(w[3]);
        if (!mn || !mx || !step) fail(f.path, "data file pattern '" + v + "' needs integer min, max and step");
        if (*step == 0 || (*mx - *mn) / *step < 0)
            fail(f.path, "data file pattern '" + v + "': step " + std::to_string(*step) + " does not go from min to max");
        const std::int64_t count = (*mx - *mn) / *step + 1;
        if (count > 1000000) fail(f.path, "data file pattern '" + v + "' names more than a million files");
        for (std::int64_t i = 0; i < count; ++i) f.files.push_back(joinPath(dir, expandPattern(f.path, w[0], *mn + i * *step)));
        p.info.format += ", detached (" + std::to_string(count) + " files by pattern)";
    } else {
        if (v.empty()) fail(f.path, "empty 'data file'");
        f.files.push_back(joinPath(dir, v));
        p.info.format += ", detached";
    }
}

// The fields that say where the voxels are and how they are stored, read after the grid.
const std::vector<NrrdField> kDataFields = {
    {{"space origin"}, false, readOrigin},
    {{"encoding"}, true, readEncoding},
    {{"endian"}, false, readEndian},
    {{"line skip", "lineskip"}, false, readLineSkip},
    {{"byte skip", "byteskip"}, false, readByteSkip},
    {{"data file", "datafile"}, false, readDataFile},
};

void addPieces(const NrrdFields& f, Parsed& p) {
    for (const auto& file : f.files) {
        DataPiece piece;
        piece.path = file;
        piece.encoding = f.encoding;
        std::uint64_t off = f.attached ? f.header->dataOffset : 0;
        if (f.lineSkip > 0) off = offsetAfterLines(f.path, file, off, static_cast<std::uint64_t>(f.lineSkip));
        piece.fileOffset = off;
        if (f.byteSkip == -1) piece.fromEnd = true;
        else if (f.encoding == Encoding::Raw) piece.fileOffset += static_cast<std::uint64_t>(f.byteSkip);
        else piece.skip = static_cast<std::uint64_t>(f.byteSkip);
        p.spec.pieces.push_back(piece);
    }
}

} // namespace

Parsed parseNrrd(const std::string& path, const LoadOptions&) {
    const TextHeader h = readTextHeader(path, TextHeader::Style::Nrrd);
    const std::string& magic = h.firstLine;
    if (magic.size() < 8 || magic.compare(0, 7, "NRRD000") != 0 || !std::isdigit(static_cast<unsigned char>(magic[7])))
        fail(path, "not a NRRD file (no NRRD000x magic)");
    Parsed p;
    p.info.path = path;
    p.info.format = "NRRD";
    p.spec.file = path;
    NrrdFields f;
    f.path = path;
    f.header = &h;
    readFields(kAxisFields, h, f, p);
    setGeometry(f, p);
    readFields(kDataFields, h, f, p);
    addPieces(f, p);
    distributeBytes(p.spec);
    validateSpec(p.spec);
    fillTypeInfo(p);
    return p;
}

} // namespace halo::io
