#pragma once
// Reading scalar volumes from the files illustrators bring: DICOM series, NRRD, NIfTI-1/2,
// MetaImage, raw (dims in the name or given), Stanford/VolVis .dat, Voreen .dat/.vvd and TIFF
// stacks. See docs/volume-formats.md for which library handles which format.
//
// Every function here throws halo::InputError for a file that cannot be used; the message starts
// with the path of the offending file and says what is wrong. loadVolume throws halo::Cancelled
// when the progress callback returns false.
#include "halo/Volume.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace halo {

struct LoadOptions {
    // --- Raw files (headerless). Used when the file name does not carry them, or to override it
    // (`name_103x94x161_uint8.raw`; an optional `_be`/`_le` token gives the byte order).
    glm::ivec3 rawDims{0, 0, 0};   ///< all > 0 to override
    std::string rawType;           ///< "uint8", "int8", "uint16", "int16", "uint32", "int32",
                                   ///< "float32", "float64"; empty = from the file name
    bool rawBigEndian = false;     ///< byte order of raw files whose name does not say
    std::uint64_t rawOffset = 0;   ///< bytes to skip at the start of a raw file
    glm::dvec3 rawSpacing{0, 0, 0};///< all > 0 to set the spacing of a raw file (default 1 1 1)

    // --- DICOM. A folder holding several series: the one with this SeriesInstanceUID, else
    // the series of the file given, else the largest (the choice is reported in VolumeInfo::notes).
    std::string dicomSeries;

    /// Colour volumes (RGB DICOM, RGB TIFF stacks, RGB NRRD): what their scalar values, which
    /// the transfer function's opacity and the halos' seeds read, are made of.
    ColorScalar colorScalar = ColorScalar::Luminance;

    /// Largest voxel buffer the load may allocate (after downsampling).
    std::size_t maxBytes = std::size_t(16) << 30;
    /// Integer downsampling factor per axis (1 = none). Box filter, applied while reading, so
    /// peak memory stays near the output's bytes. Spacing grows by the factor.
    int downsample = 1;
    /// Called with the fraction done (0..1) a few hundred times per load; return false to cancel
    /// (loadVolume then throws halo::Cancelled).
    std::function<bool(double)> progress;
};

/// What a file holds, from its header(s).
struct VolumeInfo {
    std::string path;
    std::string format;        ///< "NRRD", "NIfTI-1", "NIfTI-2", "MetaImage", "DICOM", "raw",
                               ///< "VolVis .dat", "Voreen .dat", "Voreen .vvd", "TIFF stack"
    glm::ivec3 dims{0, 0, 0};  ///< dimensions in the file (before downsampling)
    VoxelType type = VoxelType::UInt8; ///< type of the loaded volume (see sourceType)
    std::string sourceType;    ///< sample type in the file, e.g. "int16 big-endian", "uint16 (12 bits)"
    glm::dvec3 spacing{1, 1, 1};       ///< mm, in the file (before downsampling)
    glm::dmat3 direction{1.0}; ///< columns: LPS patient directions of the index axes i, j, k
    glm::dvec3 origin{0, 0, 0};///< LPS position (mm) of the centre of voxel (0,0,0), where known
    /// Whether `direction` is what the file states (DICOM ImageOrientationPatient with slice
    /// positions, a NIfTI sform or qform code > 0, an anatomical NRRD space with space directions,
    /// a MetaImage matrix). False (the default: a reader must find it) when the file stores none
    /// and the reader assumed one: NRRD with only spacings, raw, TIFF stacks, .dat/.vvd, Analyze.
    bool orientationKnown = false;
    std::string modality;      ///< "CT", "MR", ... where the file says
    double rescaleSlope = 1, rescaleIntercept = 0; ///< applied to the stored values
    int downsample = 1;        ///< factor the load used
    std::string seriesUid;     ///< DICOM SeriesInstanceUID
    bool color = false;        ///< RGB (or RGBA: alpha left out) samples; loads as a colour volume
    ColorScalar colorScalar = ColorScalar::Luminance; ///< colour volumes: what the values are made of
    std::vector<std::string> notes; ///< things the user should know, e.g.
                                    ///< "folder holds 3 series; took the largest (35 slices)"
};

/// One series in a DICOM folder tree or patient CD, for letting the user pick (from the files'
/// headers; no pixel data is read).
struct DicomSeriesInfo {
    std::string uid;           ///< SeriesInstanceUID
    std::string description;   ///< SeriesDescription
    std::string modality;
    std::string patient;       ///< PatientName as stored (DICOM's ^ between name parts)
    std::string study;         ///< StudyDescription
    std::string date;          ///< StudyDate (else SeriesDate), YYYYMMDD as stored
    int number = 0;            ///< SeriesNumber
    std::string folder;        ///< where its first file lies
    int slices = 0;            ///< files (a multi-frame file counts once)
    glm::ivec2 size{0, 0};     ///< columns x rows
    /// The files the reader stacks, in its order (by position along the slice normal, else by
    /// InstanceNumber); slices of another orientation or size (localizers) are not among them.
    /// From a DICOMDIR: the files it lists, in InstanceNumber order (its records hold no positions).
    std::vector<std::string> files;
};

/// A small picture of a series' middle slice, for a series browser.
struct SeriesThumbnail {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb; ///< width*height pixels, 8-bit RGB, rows top to bottom (grey: r = g = b)
    bool color = false;            ///< an RGB series' colours (else a windowed grey slice)
    std::string file;              ///< the file shown
    int frame = 0;                 ///< its frame shown (the middle one of a multi-frame file)
};

/// Reads the header(s) only (cheap; for DICOM, every file's header). Throws InputError.
VolumeInfo probeVolume(const std::string& path, const LoadOptions& options = {});

/// Loads a volume. `info`, if given, receives what probeVolume would say plus the load's notes.
/// Throws InputError, or Cancelled when options.progress returns false.
Volume loadVolume(const std::string& path, const LoadOptions& options = {},
                  VolumeInfo* info = nullptr);

/// The series in a DICOM folder tree (or in the folder of a DICOM file), largest first. A patient
/// CD (a DICOMDIR, or a folder holding one) lists from the index's records, reading one header a
/// series; files that are not images, or that it does not list, are left out and noted in
/// `notes`. Throws InputError naming a DICOMDIR that lists no series.
std::vector<DicomSeriesInfo> listDicomSeries(const std::string& path, std::vector<std::string>* notes = nullptr);
/// The text `halo-render --list-series PATH` prints: two lines a series, numbered from 1 in
/// listDicomSeries order (number, modality, slices, size, date, patient | study | number and
/// description; then the UID and the folder).
std::string formatDicomSeries(const std::vector<DicomSeriesInfo>& series);
/// The SeriesInstanceUID that `which` names in the DICOM data at `path`: a number in the list's
/// order (from 1) or a UID. Throws InputError naming the path and the choices otherwise.
std::string pickDicomSeries(const std::string& path, const std::string& which);
/// The middle slice of a series of listDicomSeries (the middle of its `files`; of a multi-frame
/// file, the middle frame), scaled to fit maxSize x maxSize keeping its shape in mm (never
/// enlarged). Grey slices are windowed from their 1st to their 99th percentile value, MONOCHROME1
/// inverted. Reads one file: its header and pixel data, decoded as loadVolume decodes them.
/// Throws InputError naming the file when it cannot be read or decoded.
SeriesThumbnail dicomSeriesThumbnail(const DicomSeriesInfo& series, int maxSize = 96);
/// The same for the series with this SeriesInstanceUID in the DICOM data at `path` (which it
/// lists first). Throws InputError naming the path when the series is not there.
SeriesThumbnail dicomSeriesThumbnail(const std::string& path, const std::string& seriesUid, int maxSize = 96);

/// Smallest downsampling factor that makes the volume fit both a 3D texture of maxTextureSize
/// per axis and maxBytes (1 when it fits as it is). Use it to offer a smaller load.
int suggestDownsample(const VolumeInfo& info, int maxTextureSize, std::size_t maxBytes);

/// The text `halo-render --info FILE` prints: file, format, dimensions, spacing, extent, type,
/// value range, modality, orientation, notes. Several lines, ending in a newline.
std::string formatVolumeInfo(const Volume& volume, const VolumeInfo& info);

/// Three-letter anatomical code of the index axes, e.g. "LPS" (i towards Left, j Posterior,
/// k Superior), "RAS"; a lower-case letter marks an oblique axis (closest direction).
std::string orientationCode(const glm::dmat3& direction);

} // namespace halo
