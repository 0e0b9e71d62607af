#pragma once
// Internal: what the DICOM reader (DicomReader.cpp) knows of one file from its header, and the
// file's decoded pixel data - shared with the series thumbnails (DicomThumbnail.cpp).
#include "halo/VolumeIO.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

class DcmItem;
class DcmTagKey;

namespace halo::io {

/// The longest header value (bytes) the readers take; longer ones read as absent.
constexpr unsigned long kMaxDicomHeaderValue = 1 << 16;
/// A header element's value as text (multiple values joined by backslashes, trimmed), or empty
/// when it is absent or longer than kMaxDicomHeaderValue.
std::string dicomString(DcmItem* item, const DcmTagKey& tag);

/// DCMTK's one-time set-up for every DICOM reader here: its log quietened (our errors say what
/// went wrong) and its JPEG, JPEG-LS and RLE decoders registered.
void initDcmtk();

struct DicomSlice {
    std::string path;
    std::string uid, description, modality, photometric;
    std::string patient, study, date;  // PatientName, StudyDescription, StudyDate (or SeriesDate)
    int seriesNumber = 0;
    int rows = 0, cols = 0, bitsAllocated = 0, bitsStored = 0, highBit = -1, pixelRep = 0, spp = 1;
    int frames = 1, instance = 0, planar = 0;
    double slope = 1, inter = 0;
    bool hasPos = false, hasOri = false;
    glm::dvec3 pos{0};
    double ori[6] = {1, 0, 0, 0, 1, 0};
    bool hasSpacing = false;
    glm::dvec2 pixelSpacing{1, 1}; // (row spacing, column spacing) as in DICOM
    double thickness = 0, between = 0;
    double key = 0; // position along the normal
};

/// Reads one file's header (pixel data are not loaded); nullopt, with the reason in *error,
/// when it is not a readable DICOM image.
std::optional<DicomSlice> readDicomSlice(const std::string& path, std::string* error);

/// A file's pixel data decoded (all frames, host byte order, stored bits not yet masked) by
/// DCMTK or, where its free codecs cannot (JPEG 2000), by GDCM.
struct DicomPixelData {
    const std::uint8_t* bytes = nullptr;
    std::size_t size = 0;
    std::string photometric;      ///< as the decoded data are (codecs may convert)
    int planar = 0;               ///< PlanarConfiguration of the decoded data
    std::shared_ptr<void> owner;  ///< keeps `bytes` alive
};
/// Fails naming the file when it cannot be read or decoded, or holds fewer bytes than its
/// frames need.
DicomPixelData decodeDicomPixels(const DicomSlice& s);

/// A series whose slices fall into stacks of different orientation or size keeps its main
/// stack (the reader's rule; the localizers left out are noted in info.notes).
void keepMainStack(std::vector<DicomSlice>& slices, VolumeInfo& info);

/// The files of a series' main stack in the order the reader stacks them: by position along
/// the slice normal when every slice has one, else by InstanceNumber (DicomThumbnail.cpp).
std::vector<std::string> stackedDicomFiles(std::vector<DicomSlice> slices);

/// A series as a patient CD's index lists it: what its records say (patient, study, date,
/// modality, number, description where the record has it) and its files, found on the disc, in
/// InstanceNumber order. `info.size` and `info.slices` are left for the caller.
struct IndexedSeries {
    DicomSeriesInfo info;
    std::vector<std::string> files;
};
struct DicomIndex {
    std::string dicomdir;
    std::vector<IndexedSeries> series;   ///< in the index's order
    std::vector<std::string> notes;      ///< what was left out: missing files, records that are
                                         ///< not images, files beside the index it does not list
};
/// The DICOM files (by their first bytes) in the tree below `dir`, sorted; DICOMDIRs left out.
std::vector<std::string> dicomFilesBelow(const std::string& dir);
/// The DICOMDIR that opening `path` reads: the path itself when it is a file named DICOMDIR (any
/// case), a folder's own DICOMDIR, else empty.
std::string dicomDirOf(const std::string& path);
/// Reads a DICOMDIR's records (DicomDir.cpp). nullopt, with the reason in *why, when the file is
/// not a DICOMDIR DCMTK can read; InputError naming it when it lists no series.
std::optional<DicomIndex> readDicomIndex(const std::string& dicomdir, std::string* why);
/// The index `path` opens (dicomDirOf), its notes added to `notes`; nullopt when there is none,
/// or when it cannot be read as one (a note says so, and the caller scans the folder).
std::optional<DicomIndex> openDicomIndex(const std::string& path, std::vector<std::string>& notes);
/// The series of an index, largest first, as listDicomSeries gives them; one header read a series.
std::vector<DicomSeriesInfo> listIndexedSeries(const DicomIndex& index);
/// The headers of one series' files: the one with SeriesInstanceUID `want`, or the largest when
/// `want` is empty (its UID in `uid`; the choice and skipped files noted). InputError naming the
/// DICOMDIR when there is no such series or none of its files reads.
std::vector<DicomSlice> indexedSeriesSlices(const DicomIndex& index, const std::string& want, std::string& uid,
                                            std::vector<std::string>& notes);

} // namespace halo::io
