// DICOM series through DCMTK (dcmdata + its JPEG, JPEG-LS and RLE decoders), and GDCM for the
// pixel data DCMTK cannot decode (JPEG 2000). Ours: grouping
// files into series (a folder scanned, or a patient CD's index), reading the headers, and loading
// the pixels in the order DicomPlan.cpp gives the slices after checking them.
#include "io/DicomPixels.h"
#include "io/DicomPlan.h"
#include "io/DicomSlice.h"
#include "io/IoCommon.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>
#include <dcmtk/dcmdata/dcrledrg.h>
#include <dcmtk/dcmjpeg/djdecode.h>
#include <dcmtk/dcmjpls/djdecode.h>
#include <dcmtk/oflog/oflog.h>
#include <gdcmImageReader.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

namespace fs = std::filesystem;

namespace halo::io {

void initDcmtk() {
    static std::once_flag once;
    std::call_once(once, [] {
        OFLog::configure(OFLogger::FATAL_LOG_LEVEL); // DCMTK's warnings would go to stderr
        DJDecoderRegistration::registerCodecs();
        DJLSDecoderRegistration::registerCodecs();
        DcmRLEDecoderRegistration::registerCodecs();
    });
}

namespace {

using Slice = DicomSlice;

constexpr std::uint64_t kMaxDicomFile = std::uint64_t(4) << 30;

bool hasDicomMagic(const std::string& path) {
    std::string h;
    try {
        h = readHead(path, 132);
    } catch (const InputError&) {
        return false;
    }
    if (h.size() >= 132 && h.compare(128, 4, "DICM") == 0) return true;
    // No preamble: a plausible first element (group 0x0002 or 0x0008, little endian).
    if (h.size() >= 8) {
        const unsigned g = static_cast<unsigned char>(h[0]) | (static_cast<unsigned char>(h[1]) << 8);
        const unsigned e = static_cast<unsigned char>(h[2]) | (static_cast<unsigned char>(h[3]) << 8);
        if ((g == 0x0002 || g == 0x0008) && e < 0x0100) return true;
    }
    return false;
}

} // namespace

std::string dicomString(DcmItem* d, const DcmTagKey& tag) {
    // A header value is short; one that claims more is not read (its bytes are loaded only on
    // access, and a damaged length would allocate it whatever the file holds).
    DcmElement* el = nullptr;
    if (!d || d->findAndGetElement(tag, el).bad() || !el || el->getLengthField() > kMaxDicomHeaderValue) return {};
    OFString s;
    if (el->getOFStringArray(s).good()) return trim(s.c_str());
    return {};
}

namespace {

/// Finite numbers of a multi-valued DS/IS/US element; empty when absent or damaged.
std::vector<double> getNumbers(DcmItem* d, const DcmTagKey& tag) {
    std::vector<double> out;
    const std::string s = dicomString(d, tag);
    if (s.empty()) return out;
    std::string w;
    for (std::size_t i = 0; i <= s.size(); ++i) {
        if (i == s.size() || s[i] == '\\') {
            const auto v = parseDouble(w);
            if (!v || !std::isfinite(*v)) return {};
            out.push_back(*v);
            w.clear();
        } else {
            w += s[i];
        }
    }
    return out;
}

int getInt(DcmItem* d, const DcmTagKey& tag, int def) {
    Uint16 u;
    if (d->findAndGetUint16(tag, u).good()) return u;
    const auto v = getNumbers(d, tag);
    if (!v.empty() && std::abs(v[0]) < 1e9) return static_cast<int>(v[0]);
    return def;
}

/// Decodes a file's pixel data with GDCM (all frames, host byte order, no rescale), for the
/// transfer syntaxes DCMTK's free codecs cannot decode (JPEG 2000). False with the reason.
bool decodeWithGdcm(const std::string& path, std::vector<char>& out, std::string& why, std::string& photometric,
                    int& planar) {
    static const bool quiet = [] {  // GDCM reports to stderr; our errors say what went wrong
        gdcm::Trace::SetWarning(false);
        gdcm::Trace::SetError(false);
        gdcm::Trace::SetDebug(false);
        return true;
    }();
    (void)quiet;
    gdcm::ImageReader reader;
    reader.SetFileName(path.c_str());
    if (!reader.Read()) {
        why = "the file cannot be read";
        return false;
    }
    const gdcm::Image& image = reader.GetImage();
    if (const char* pi = image.GetPhotometricInterpretation().GetString()) photometric = trim(pi);
    planar = int(image.GetPlanarConfiguration());
    const unsigned long n = image.GetBufferLength();
    if (n == 0 || n > kMaxDicomFile * 8) {
        why = "no pixel data to decode";
        return false;
    }
    out.assign(n, 0);
    if (!image.GetBuffer(out.data())) {
        why = "the compressed stream cannot be decoded (truncated or damaged)";
        return false;
    }
    return true;
}

/// Reads one file's header (large elements such as pixel data are not loaded).
std::optional<Slice> readSliceHeader(const std::string& path, std::string* error) {
    initDcmtk();
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    if (ec || size > kMaxDicomFile) {
        if (error) *error = "file too large for a DICOM slice";
        return std::nullopt;
    }
    DcmFileFormat ff;
    const OFCondition c = ff.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, 4096, ERM_autoDetect);
    if (c.bad()) {
        if (error) *error = std::string("not readable as DICOM: ") + c.text();
        return std::nullopt;
    }
    DcmDataset* d = ff.getDataset();
    Slice s;
    s.path = path;
    s.uid = dicomString(d, DCM_SeriesInstanceUID);
    s.description = dicomString(d, DCM_SeriesDescription);
    s.modality = dicomString(d, DCM_Modality);
    s.patient = dicomString(d, DCM_PatientName);
    s.study = dicomString(d, DCM_StudyDescription);
    s.date = dicomString(d, DCM_StudyDate);
    if (s.date.empty()) s.date = dicomString(d, DCM_SeriesDate);
    s.seriesNumber = getInt(d, DCM_SeriesNumber, 0);
    s.photometric = dicomString(d, DCM_PhotometricInterpretation);
    s.rows = getInt(d, DCM_Rows, 0);
    s.cols = getInt(d, DCM_Columns, 0);
    if (s.rows <= 0 || s.cols <= 0 || !d->tagExists(DCM_PixelData)) {
        if (error) *error = "DICOM file without an image (no Rows/Columns/PixelData)";
        return std::nullopt;
    }
    s.bitsAllocated = getInt(d, DCM_BitsAllocated, 16);
    s.bitsStored = getInt(d, DCM_BitsStored, s.bitsAllocated);
    s.highBit = getInt(d, DCM_HighBit, s.bitsStored - 1);
    s.pixelRep = getInt(d, DCM_PixelRepresentation, 0);
    s.spp = getInt(d, DCM_SamplesPerPixel, 1);
    s.planar = getInt(d, DCM_PlanarConfiguration, 0);
    s.frames = getInt(d, DCM_NumberOfFrames, 1);
    s.instance = getInt(d, DCM_InstanceNumber, 0);
    const auto sl = getNumbers(d, DCM_RescaleSlope), in = getNumbers(d, DCM_RescaleIntercept);
    if (!sl.empty() && sl[0] != 0) s.slope = sl[0];
    if (!in.empty()) s.inter = in[0];
    const auto ipp = getNumbers(d, DCM_ImagePositionPatient);
    if (ipp.size() >= 3) s.hasPos = true, s.pos = glm::dvec3(ipp[0], ipp[1], ipp[2]);
    const auto iop = getNumbers(d, DCM_ImageOrientationPatient);
    if (iop.size() >= 6) {
        s.hasOri = true;
        std::copy(iop.begin(), iop.begin() + 6, s.ori);
    }
    auto ps = getNumbers(d, DCM_PixelSpacing);
    if (ps.size() < 2) ps = getNumbers(d, DCM_ImagerPixelSpacing);
    if (ps.size() >= 2) s.hasSpacing = true, s.pixelSpacing = glm::dvec2(ps[0], ps[1]);
    const auto th = getNumbers(d, DCM_SliceThickness), sb = getNumbers(d, DCM_SpacingBetweenSlices);
    if (!th.empty()) s.thickness = th[0];
    if (!sb.empty()) s.between = sb[0];
    return s;
}

std::string fileName(const std::string& p) { return fs::path(p).filename().string(); }


// A patient CD's index: the file named DICOMDIR (any case), read by DicomDir.cpp; one that is
// not an index DCMTK can read opens the tree below its folder, scanned header by header.
bool isDicomDir(const std::string& path) {
    std::error_code ec;
    return lower(fs::path(path).filename().string()) == "dicomdir" && fs::is_regular_file(path, ec);
}

std::map<std::string, std::vector<Slice>> scanSeries(const std::string& path, std::string* seriesOfFile,
                                                      std::string* folder, std::string* skipped = nullptr) {
    std::error_code ec;
    const bool dicomDir = isDicomDir(path);
    const bool isDir = dicomDir || fs::is_directory(path, ec);
    if (!isDir) {
        regularFileSize(path, path);
        std::string err;
        auto s = readSliceHeader(path, &err);
        if (!s) fail(path, err);
        *seriesOfFile = s->uid;
    }
    *folder = isDir && !dicomDir ? path : parentDir(path);
    std::map<std::string, std::vector<Slice>> series;
    bool sawGiven = isDir;
    std::error_code ec2;
    const fs::path given = isDir ? fs::path() : fs::weakly_canonical(path, ec2);
    std::string firstError;
    int unreadable = 0;
    for (const auto& f : dicomFilesBelow(*folder)) {
        std::string err;
        auto s = readSliceHeader(f, &err);
        if (!s) {
            if (firstError.empty()) firstError = fileName(f) + ": " + err;
            ++unreadable;
            continue;
        }
        if (!sawGiven && fs::weakly_canonical(f, ec2) == given) sawGiven = true;
        series[s->uid].push_back(std::move(*s));
    }
    if (!sawGiven) series[*seriesOfFile].push_back(*readSliceHeader(path, nullptr));
    if (series.empty())
        fail(path, firstError.empty() ? std::string(isDir ? "folder holds no DICOM images (nor TIFF files)" : "no DICOM image found")
                                      : "no readable DICOM image (" + std::to_string(unreadable) + " unreadable; " + firstError + ")");
    if (unreadable && skipped) *skipped = std::to_string(unreadable) + " DICOM file(s) skipped as unreadable (" + firstError + ")";
    return series;
}

// The slices of the series a folder scan picks: the requested one, the file's own, else the largest.
std::vector<Slice> scannedSeries(const std::string& path, const LoadOptions& o, VolumeInfo& info, std::string& uid) {
    std::string own, folder, skipped;
    auto series = scanSeries(path, &own, &folder, &skipped);
    std::error_code ec;
    const bool fromFile = !fs::is_directory(path, ec) && !isDicomDir(path);
    if (!skipped.empty()) info.notes.push_back(skipped);
    if (!o.dicomSeries.empty()) {
        if (!series.count(o.dicomSeries)) fail(path, "no series with SeriesInstanceUID " + o.dicomSeries);
        uid = o.dicomSeries;
    } else if (fromFile) {
        uid = own;
    } else {
        std::size_t best = 0;
        for (const auto& [u, sl] : series)
            if (sl.size() > best) best = sl.size(), uid = u;
    }
    if (!series.count(uid)) fail(path, "the file's series was not found in its folder");
    std::vector<Slice> slices = std::move(series[uid]);
    if (series.size() > 1) {
        const std::string how = !o.dicomSeries.empty() ? "took the requested one"
                                : fromFile            ? "took the series of the file given"
                                                      : "took the largest";
        info.notes.push_back("folder holds " + std::to_string(series.size()) + " series; " + how + " (" +
                             std::to_string(slices.size()) + " slices" +
                             (slices[0].description.empty() ? std::string() : ", '" + slices[0].description + "'") + ")");
    }
    return slices;
}

DicomPlan plan(const std::string& path, const LoadOptions& o) {
    DicomPlan p;
    p.info.path = path;
    p.info.format = "DICOM";
    std::string uid;
    // A patient CD opens from its index: only the chosen series' headers are read.
    std::error_code ec;
    const bool mayIndex = isDicomDir(path) || fs::is_directory(path, ec);
    const auto index = mayIndex ? openDicomIndex(path, p.info.notes) : std::nullopt;
    std::vector<Slice> slices = index ? indexedSeriesSlices(*index, o.dicomSeries, uid, p.info.notes)
                                      : scannedSeries(path, o, p.info, uid);
    planSeries(std::move(slices), path, uid, p);  // messages name what the user opened
    return p;
}

} // namespace

std::optional<DicomSlice> readDicomSlice(const std::string& path, std::string* error) { return readSliceHeader(path, error); }

DicomPixelData decodeDicomPixels(const DicomSlice& s) {
    initDcmtk();
    struct Held {
        DcmFileFormat ff;
        std::vector<char> decoded;  // GDCM's output, when DCMTK cannot decode the file
    };
    const auto held = std::make_shared<Held>();
    DicomPixelData out{nullptr, 0, s.photometric, s.planar, held};
    const OFCondition c = held->ff.loadFile(s.path.c_str(), EXS_Unknown, EGL_noChange, DCM_MaxReadLength, ERM_autoDetect);
    if (c.bad()) fail(s.path, std::string("cannot read DICOM: ") + c.text());
    DcmDataset* d = held->ff.getDataset();
    bool viaDcmtk = true;
    if (DcmXfer(d->getOriginalXfer()).isEncapsulated()) {
        const OFCondition r = d->chooseRepresentation(EXS_LittleEndianExplicit, nullptr);
        if (r.bad() || !d->canWriteXfer(EXS_LittleEndianExplicit)) {
            // JPEG 2000 and anything else DCMTK's free codecs lack: GDCM decodes it.
            std::string why;
            if (!decodeWithGdcm(s.path, held->decoded, why, out.photometric, out.planar))
                fail(s.path, std::string("cannot decompress pixel data (transfer syntax ") +
                                 DcmXfer(d->getOriginalXfer()).getXferName() + "): DCMTK: " + r.text() + "; GDCM: " + why);
            viaDcmtk = false;
            out.bytes = reinterpret_cast<const std::uint8_t*>(held->decoded.data());
            out.size = held->decoded.size();
        }
    }
    if (viaDcmtk) {
        DcmElement* el = nullptr;
        if (d->findAndGetElement(DCM_PixelData, el).bad() || !el) fail(s.path, "no pixel data");
        Uint8* raw = nullptr;
        if (el->getUint8Array(raw).bad() || !raw) fail(s.path, "pixel data cannot be read");
        out.bytes = raw;
        out.size = el->getLength();
        out.photometric = dicomString(d, DCM_PhotometricInterpretation);
        out.planar = getInt(d, DCM_PlanarConfiguration, 0);
    }
    const std::size_t need = std::size_t(s.rows) * std::size_t(s.cols) * std::size_t(std::max(s.bitsAllocated, 0) / 8) *
                             std::size_t(std::max(s.spp, 0)) * std::size_t(std::max(s.frames, 0));
    if (out.size < need)
        fail(s.path, "pixel data hold " + std::to_string(out.size) + " bytes, " + std::to_string(s.cols) + "x" +
                         std::to_string(s.rows) + "x" + std::to_string(s.frames) + " needs " + std::to_string(need));
    return out;
}

bool looksLikeDicom(const std::string& path) { return hasDicomMagic(path); }

VolumeInfo probeDicom(const std::string& path, const LoadOptions& o) { return plan(path, o).info; }

std::vector<DicomSeriesInfo> listDicom(const std::string& path, std::vector<std::string>* notes) {
    std::vector<std::string> local;
    std::error_code ec;
    if (isDicomDir(path) || fs::is_directory(path, ec))
        if (const auto index = openDicomIndex(path, notes ? *notes : local)) return listIndexedSeries(*index);
    std::string own, folder;
    auto series = scanSeries(path, &own, &folder);
    std::vector<DicomSeriesInfo> out;
    for (const auto& [uid, sl] : series) {
        DicomSeriesInfo s;
        s.uid = uid;
        s.description = sl[0].description;
        s.modality = sl[0].modality;
        s.patient = sl[0].patient;
        s.study = sl[0].study;
        s.date = sl[0].date;
        s.number = sl[0].seriesNumber;
        s.folder = parentDir(sl[0].path);
        s.slices = static_cast<int>(sl.size());
        s.size = glm::ivec2(sl[0].cols, sl[0].rows);
        s.files = stackedDicomFiles(sl);
        out.push_back(s);
    }
    std::stable_sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.slices > y.slices; });
    return out;
}

Volume loadDicom(const std::string& path, const LoadOptions& o, VolumeInfo& info) {
    DicomPlan p = plan(path, o);
    info = p.info;
    info.downsample = o.downsample;
    const Slice& a = p.slices.front();
    const std::size_t perFrame = static_cast<std::size_t>(a.rows) * a.cols;
    const std::size_t bps = static_cast<std::size_t>(a.bitsAllocated / 8) * static_cast<std::size_t>(a.spp);
    VolumeBuilder b(path, info.dims, info.type, info.spacing, o);
    std::vector<std::uint8_t> buf(perFrame * bps), rgb;
    for (const Slice& s : p.slices) {
        const DicomPixelData pd = decodeDicomPixels(s);
        const Uint8* px = pd.bytes;
        const std::string& photometric = pd.photometric;
        const int planar = pd.planar;
        for (int f = 0; f < s.frames; ++f) {
            std::memcpy(buf.data(), px + perFrame * bps * static_cast<std::size_t>(f), buf.size());
            if (info.color) {
                if (photometric != "RGB" && photometric != "YBR_FULL")
                    fail(s.path, "colour pixel data in " + photometric + " after decoding (RGB or YBR_FULL expected)");
                colorFrameToRgb(buf.data(), perFrame, a.bitsAllocated, a.bitsStored, planar == 1, photometric, rgb);
                b.addColorSlice(rgb.data(), SampleType::UInt8, false, 3);
                continue;
            }
            const bool sign = a.pixelRep == 1;
            switch (a.bitsAllocated) {
            case 8: maskBits<std::int8_t>(buf.data(), perFrame, a.bitsStored, a.highBit, sign); break;
            case 16: maskBits<std::int16_t>(buf.data(), perFrame, a.bitsStored, a.highBit, sign); break;
            default: maskBits<std::int32_t>(buf.data(), perFrame, a.bitsStored, a.highBit, sign); break;
            }
            // DCMTK gives pixel words in the host's byte order.
            b.addSlice(buf.data(), p.stored, false, s.slope, s.inter);
        }
    }
    Volume v = b.finish();
    v.setDirection(info.direction);
    v.modality = info.modality;
    v.source = path;
    return v;
}

} // namespace halo::io
