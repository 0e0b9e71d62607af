#pragma once
// Internal helpers shared by the volume readers, one job a file: text parsing and the error every
// reader throws (TextParsing.cpp), files and gzip heads (Files.cpp), sample types (Samples.cpp),
// checking and loading a header's data description (RawSpec.cpp), the raw/zlib/gzip piece reader
// (PieceReader.cpp), and the streaming, downsampling volume builder (VolumeBuilder.cpp).
#include "halo/Error.h"
#include "halo/Strings.h"
#include "halo/VolumeIO.h"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace halo::io {

/// Throws InputError("<file>: <problem>").
[[noreturn]] void fail(const std::string& file, const std::string& problem);

// ---- text helpers ---------------------------------------------------------------------------
std::string trim(std::string_view s);
using text::lower;  // halo/Strings.h: the model needs them too
std::vector<std::string> splitWords(std::string_view s);
using text::endsWith; // case-insensitive
/// Strict number parsing (whole string, after trimming). nullopt when not a number.
std::optional<double> parseDouble(std::string_view s);
std::optional<std::int64_t> parseInt(std::string_view s);
/// Parses exactly n numbers; fails with a message naming `what`.
std::vector<double> parseNumbers(const std::string& file, const std::string& what,
                                 std::string_view s, std::size_t n);

// ---- files ----------------------------------------------------------------------------------
std::string parentDir(const std::string& path);
std::string joinPath(const std::string& dir, const std::string& name); // keeps absolute names
/// Size of a regular file; fails (naming `file`, the header that refers to it) when it is
/// missing, not a regular file or unreadable.
std::uint64_t regularFileSize(const std::string& file, const std::string& path);

class File {
public:
    File(const std::string& messageFile, const std::string& path);
    ~File();
    File(const File&) = delete;
    File& operator=(const File&) = delete;
    std::uint64_t size() const { return size_; }
    void seek(std::uint64_t offset);
    /// Reads up to n bytes; returns the count (short only at the end of the file).
    std::size_t read(void* dst, std::size_t n);
    /// Reads exactly n bytes or fails with "file ends early".
    void readExact(void* dst, std::size_t n, const char* what);
    const std::string& path() const { return path_; }

private:
    std::string message_, path_;
    std::FILE* f_ = nullptr;
    std::uint64_t size_ = 0;
};

/// Reads the start of a file (at most maxBytes) - for magic numbers and text headers.
std::string readHead(const std::string& path, std::size_t maxBytes);
/// Reads up to n decoded bytes from the start of a gzip/zlib file (for NIfTI .nii.gz headers).
std::string readGzipHead(const std::string& path, std::size_t n);

// ---- samples --------------------------------------------------------------------------------
enum class SampleType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64 };
std::size_t sampleSize(SampleType t);
const char* sampleTypeName(SampleType t);
bool isIntegerSample(SampleType t);
/// "uint8", "int16", "float32", "float", "double", "u8"... (lower case); nullopt if unknown.
std::optional<SampleType> sampleTypeFromName(const std::string& name);

/// The loaded type for samples of type t mapped by v*slope+inter. `range` is the actual range
/// of the stored samples if known. nullopt: the range is needed to decide (scan the data).
std::optional<VoxelType> chooseVoxelType(SampleType t, double slope, double inter,
                                         const std::optional<std::pair<double, double>>& range);

// ---- data layout described by a header ------------------------------------------------------
enum class Encoding { Raw, Zlib /* zlib or gzip, detected from the stream */ };

struct DataPiece {
    std::string path;
    std::uint64_t fileOffset = 0; ///< where this piece's (encoded) data starts in the file
    bool fromEnd = false;         ///< raw only: the voxel bytes are the last bytes of the file
    std::uint64_t skip = 0;       ///< decoded bytes to skip before the voxel bytes
    std::uint64_t bytes = 0;      ///< decoded voxel bytes in this piece
    std::uint64_t encodedBytes = 0; ///< compressed bytes available (0: to the end of the file)
    Encoding encoding = Encoding::Raw;
};

struct RawSpec {
    std::string file;             ///< named in messages (usually the header)
    glm::ivec3 dims{0, 0, 0};
    SampleType sample = SampleType::UInt8;
    bool bigEndian = false;
    double slope = 1, inter = 0;
    /// Samples a voxel, interleaved: 1, or 3 / 4 for RGB / RGBA colour (the first axis of a
    /// NRRD's sizes).
    int components = 1;
    std::vector<DataPiece> pieces; ///< concatenated in order; their bytes add up to the volume
};

/// A header's parse result: what the file is, and where its voxels are.
struct Parsed {
    VolumeInfo info;
    RawSpec spec;
};

/// Voxel count of header-claimed dimensions; fails unless all are >= 1 and the count and the
/// byte size fit comfortably in 64 bits.
std::uint64_t checkedVoxelCount(const std::string& file, std::int64_t nx, std::int64_t ny,
                                std::int64_t nz, std::size_t bytesPerVoxel);
/// Fails unless every component is finite and > 0.
void checkSpacing(const std::string& file, glm::dvec3 s, const char* what = "spacing");
/// Bytes a voxel takes in the file: the sample size times the components.
std::size_t voxelBytes(const RawSpec& spec);
/// Splits the volume's bytes evenly over the pieces (each piece.bytes), checking divisibility.
void distributeBytes(RawSpec& spec);
/// Checks every piece against its file before anything is allocated: the file exists and is
/// regular, raw data fits inside it, compressed data could plausibly expand to the size.
/// Resolves fromEnd offsets.
void validateSpec(RawSpec& spec);
/// Fills info.type (deciding from the type alone; for 32/64-bit integers the load scans).
void fillTypeInfo(Parsed& p);
/// Loads a validated spec (scanning the value range first when the type needs it).
Volume loadSpec(Parsed& p, const LoadOptions& options);

/// Reads a spec's decoded voxel bytes in order, across its pieces.
class PieceReader {
public:
    explicit PieceReader(const RawSpec& spec);
    ~PieceReader();
    /// Reads exactly n bytes or fails ("data end after X of Y bytes").
    void read(std::uint8_t* dst, std::size_t n);

private:
    struct Source;
    void openPiece();
    const RawSpec& spec_;
    std::size_t next_ = 0;
    std::uint64_t left_ = 0; // voxel bytes left in the open piece
    std::unique_ptr<Source> src_;
};

// ---- the builder ----------------------------------------------------------------------------
/// Receives a volume slice by slice (z) and writes it, converted and downsampled, into the
/// output volume. Only the output, one output slice of accumulators and the caller's slice
/// buffer are in memory.
class VolumeBuilder {
public:
    VolumeBuilder(const std::string& file, glm::ivec3 inDims, VoxelType out, glm::dvec3 spacing,
                  const LoadOptions& options, double progressFrom = 0, double progressTo = 1);
    /// The next z slice, dims.x*dims.y samples of type t (byte-swapped first if swap).
    void addSlice(const std::uint8_t* samples, SampleType t, bool swap, double slope = 1,
                  double inter = 0);
    /// The next z slice of a colour volume: dims.x*dims.y pixels of `components` (3 or 4; a
    /// fourth, alpha, is left out) samples each, interleaved, or `planar` (all red, then all
    /// green, then all blue), 8- or 16-bit unsigned (16-bit components are scaled to 8 bits). The
    /// builder must have been made for uint8 values; finish() derives them from the colours.
    void addColorSlice(const std::uint8_t* samples, SampleType t, bool swap, int components, bool planar = false);
    /// The finished volume (statistics updated). Fails if slices are missing.
    Volume finish();
    glm::ivec3 outDims() const { return out_; }

private:
    void flush();
    void flushColors();
    void advance();
    std::string file_;
    glm::ivec3 in_, out_;
    int f_;
    Volume vol_;
    std::vector<double> acc_;
    std::vector<std::uint8_t> colors_;  // colour volumes: 3 bytes an output voxel
    std::vector<double> colorAcc_;      // downsampling: 3 sums an output pixel of the slice
    ColorScalar colorScalar_ = ColorScalar::Luminance;
    int z_ = 0;
    double p0_, p1_;
    std::function<bool(double)> progress_;
};

/// Calls the progress callback; throws Cancelled when it returns false.
void reportProgress(const LoadOptions& o, double fraction);

// ---- geometry -------------------------------------------------------------------------------
/// Normalises the columns of m (returned) and gives their lengths; fails on a zero,
/// non-finite or degenerate (parallel) set of axes.
glm::dmat3 normalizedAxes(const std::string& file, const glm::dmat3& m, glm::dvec3* lengths);

// ---- the readers (each in its own file) -----------------------------------------------------
Parsed parseNrrd(const std::string& path, const LoadOptions& o);
Parsed parseNifti(const std::string& path, const LoadOptions& o);
Parsed parseMetaImage(const std::string& path, const LoadOptions& o);
Parsed parseRaw(const std::string& path, const LoadOptions& o);
Parsed parseVolVisDat(const std::string& path, const LoadOptions& o);
Parsed parseVoreenDat(const std::string& path, const LoadOptions& o);
Parsed parseVoreenVvd(const std::string& path, const LoadOptions& o);
/// True when a .dat file is a Voreen text header (else it is taken as a binary VolVis .dat).
bool looksLikeVoreenDat(const std::string& path);

VolumeInfo probeDicom(const std::string& path, const LoadOptions& o);
Volume loadDicom(const std::string& path, const LoadOptions& o, VolumeInfo& info);
std::vector<DicomSeriesInfo> listDicom(const std::string& path, std::vector<std::string>* notes);
/// True when the file starts like DICOM (preamble + "DICM", or a plausible first tag).
bool looksLikeDicom(const std::string& path);

VolumeInfo probeTiff(const std::string& path, const LoadOptions& o);
Volume loadTiff(const std::string& path, const LoadOptions& o, VolumeInfo& info);
bool isTiffName(const std::string& path);

} // namespace halo::io
