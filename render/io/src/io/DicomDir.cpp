// A patient CD's index, the DICOMDIR, read through DCMTK's DICOMDIR support (DcmDicomDir: the
// directory record sequence with its offsets resolved into a tree). Ours: taking the PATIENT /
// STUDY / SERIES / IMAGE records' attributes and their ReferencedFileIDs, finding the files on
// the disc (CDs are often mounted with lower-case names), and the notes on what is left out.
// Listing a CD from its index reads one file's header a series (for the image size), not every
// header on the disc: a CD of 5000 files lists in a small fraction of a folder scan's time.
#include "io/DicomSlice.h"
#include "io/IoCommon.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdicdir.h>
#include <dcmtk/dcmdata/dcdirrec.h>
#include <dcmtk/dcmdata/dctk.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace halo::io {

namespace {

std::string fileName(const std::string& p) { return fs::path(p).filename().string(); }

std::string str(DcmItem* r, const DcmTagKey& tag) { return dicomString(r, tag); }

int integer(DcmItem* r, const DcmTagKey& tag) {
    const auto v = parseDouble(str(r, tag));
    return v && std::abs(*v) < 1e9 ? static_cast<int>(*v) : 0;
}

// A record whose RecordInUseFlag is 0 was deleted from the index and stays only as a hole.
bool inUse(DcmDirectoryRecord* r) {
    Uint16 flag = 0xFFFF;
    return r->findAndGetUint16(DCM_RecordInUseFlag, flag).bad() || flag != 0;
}

// Finds a ReferencedFileID's file below the CD's root. The ID's components are upper case as
// written; a disc mounted without Rock Ridge/Joliet may show them in lower case, or with ISO
// 9660's ";1" version. Each folder is listed once and the names looked up in the listing, so a
// CD's 5000 files cost one listing a folder and no call on the file itself.
class FileFinder {
public:
    explicit FileFinder(fs::path root) : root_(std::move(root)) {}

    /// The file's path, or empty when it is absent or the ID leaves the CD ("..").
    std::string find(const std::string& id) {
        fs::path p = root_;
        std::string part;
        bool isFile = false;
        for (std::size_t i = 0; i <= id.size(); ++i) {
            if (i < id.size() && id[i] != '\\' && id[i] != '/') {
                part += id[i];
                continue;
            }
            part = trim(part);
            if (part == ".." || part == ".") return {};
            if (!part.empty()) {
                const Entry* e = entry(p, part);
                if (!e) return {};
                p /= e->name;
                isFile = e->file;
            }
            part.clear();
        }
        return isFile ? p.string() : std::string();
    }

private:
    struct Entry {
        std::string name;
        bool file = false;
    };
    struct Listing {
        std::map<std::string, Entry> exact, folded;
    };

    const Entry* entry(const fs::path& dir, const std::string& name) {
        auto it = listings_.find(dir.string());
        if (it == listings_.end()) {
            Listing l;
            std::error_code ec;
            for (const auto& e : fs::directory_iterator(dir, fs::directory_options::skip_permission_denied, ec)) {
                std::error_code ec2;
                Entry en{e.path().filename().string(), e.is_regular_file(ec2)};
                std::string key = lower(en.name);
                if (key.size() > 2 && key.compare(key.size() - 2, 2, ";1") == 0) key.resize(key.size() - 2);
                l.folded.emplace(key, en);
                l.exact.emplace(en.name, std::move(en));
            }
            it = listings_.emplace(dir.string(), std::move(l)).first;
        }
        const auto hit = it->second.exact.find(name);
        if (hit != it->second.exact.end()) return &hit->second;
        const auto folded = it->second.folded.find(lower(name));
        return folded == it->second.folded.end() ? nullptr : &folded->second;
    }

    fs::path root_;
    std::map<std::string, Listing> listings_;
};

// Names of the records that are not images, for the note ("2 SR DOCUMENT, 1 ENCAP DOC").
std::string recordName(DcmDirectoryRecord* r) {
    const std::string t = str(r, DCM_DirectoryRecordType);
    return t.empty() ? std::string("unnamed") : t;
}

struct Walk {
    FileFinder finder;
    DicomIndex out;
    std::map<std::string, int> otherRecords;
    int missing = 0;
    std::string firstMissing;
};

void addSeries(Walk& w, DcmDirectoryRecord* rec, const DicomSeriesInfo& parent) {
    IndexedSeries s;
    s.info = parent;
    s.info.uid = str(rec, DCM_SeriesInstanceUID);
    s.info.modality = str(rec, DCM_Modality);
    s.info.number = integer(rec, DCM_SeriesNumber);
    s.info.description = str(rec, DCM_SeriesDescription);  // optional in the record
    std::vector<std::pair<int, std::string>> files;
    for (unsigned long i = 0; i < rec->cardSub(); ++i) {
        DcmDirectoryRecord* r = rec->getSub(i);
        if (!r || !inUse(r)) continue;
        if (r->getRecordType() != ERT_Image) {
            ++w.otherRecords[recordName(r)];
            continue;
        }
        const std::string id = str(r, DCM_ReferencedFileID);
        const std::string file = id.empty() ? std::string() : w.finder.find(id);
        if (file.empty()) {
            if (w.missing++ == 0) w.firstMissing = id.empty() ? std::string("(an IMAGE record without ReferencedFileID)") : id;
            continue;
        }
        files.emplace_back(integer(r, DCM_InstanceNumber), file);
    }
    if (files.empty()) return;
    // The index's IMAGE records carry InstanceNumber, not positions: files stand in that order
    // (the reader sorts the headers of the series it opens along the slice normal).
    std::stable_sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& f : files) s.files.push_back(std::move(f.second));
    if (s.info.uid.empty()) s.info.uid = "(no SeriesInstanceUID in the DICOMDIR) " + std::to_string(w.out.series.size() + 1);
    w.out.series.push_back(std::move(s));
}

void walk(Walk& w, DcmDirectoryRecord* rec, DicomSeriesInfo context) {
    for (unsigned long i = 0; i < rec->cardSub(); ++i) {
        DcmDirectoryRecord* r = rec->getSub(i);
        if (!r || !inUse(r)) continue;
        DicomSeriesInfo c = context;
        switch (r->getRecordType()) {
        case ERT_Patient:
            c.patient = str(r, DCM_PatientName);
            walk(w, r, c);
            break;
        case ERT_Study:
            c.study = str(r, DCM_StudyDescription);
            c.date = str(r, DCM_StudyDate);
            walk(w, r, c);
            break;
        case ERT_Series: addSeries(w, r, c); break;
        default: ++w.otherRecords[recordName(r)]; break;  // HANGING PROTOCOL, PRIVATE, ... at the top
        }
    }
}

// Whether the file's meta header says it is a DICOMDIR (Media Storage Directory Storage); only
// the meta header is read. Checked before DcmDicomDir sees it: DcmDicomDir makes a new, empty
// index of a file that is not one, and writes what it made when it goes; a user's file must
// never be replaced.
bool isDirectoryStorage(const std::string& path, std::string* why) {
    DcmMetaInfo meta;
    const OFCondition c = meta.loadFile(path.c_str());
    if (c.bad()) {
        *why = std::string("no DICOM file meta header: ") + c.text();
        return false;
    }
    OFString sop;
    if (meta.findAndGetOFString(DCM_MediaStorageSOPClassUID, sop).bad() || sop != UID_MediaStorageDirectoryStorage) {
        *why = "a DICOM file, but not a DICOMDIR (MediaStorageSOPClassUID " + std::string(sop.empty() ? "absent" : sop.c_str()) + ")";
        return false;
    }
    return true;
}

} // namespace

// A folder scan (no DICOMDIR) takes the DICOM files of the whole tree below the folder, to a
// depth of 5: exports nest slices in sub-folders whatever else lies at the top.
std::vector<std::string> dicomFilesBelow(const std::string& dir) {
    std::vector<std::string> files;
    std::error_code ec;
    fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
    for (; !ec && it != end && files.size() < 100000; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') {
            it.disable_recursion_pending();
            continue;
        }
        if (it.depth() > 4) it.disable_recursion_pending();
        std::error_code ec2;
        if (lower(name) == "dicomdir" || !it->is_regular_file(ec2)) continue;
        if (looksLikeDicom(it->path().string())) files.push_back(it->path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string dicomDirOf(const std::string& path) {
    std::error_code ec;
    const fs::path p(path);
    if (lower(p.filename().string()) == "dicomdir" && fs::is_regular_file(p, ec)) return path;
    if (!fs::is_directory(p, ec)) return {};
    for (const auto& e : fs::directory_iterator(p, fs::directory_options::skip_permission_denied, ec)) {
        std::error_code ec2;
        if (lower(e.path().filename().string()) == "dicomdir" && e.is_regular_file(ec2)) return e.path().string();
    }
    return {};
}

std::optional<DicomIndex> readDicomIndex(const std::string& dicomdir, std::string* why) {
    initDcmtk();
    std::string reason;
    if (!isDirectoryStorage(dicomdir, &reason)) {
        if (why) *why = reason;
        return std::nullopt;
    }
    DcmDicomDir dir{OFFilename(dicomdir.c_str())};
    if (dir.error().bad()) {
        if (why) *why = std::string("its records cannot be read: ") + dir.error().text();
        return std::nullopt;
    }
    fs::path root = fs::path(dicomdir).parent_path();
    if (root.empty()) root = ".";
    Walk w{FileFinder(root), {}, {}, 0, {}};
    w.out.dicomdir = dicomdir;
    walk(w, &dir.getRootRecord(), DicomSeriesInfo{});
    if (w.out.series.empty())
        fail(dicomdir, w.missing ? "lists no series whose files are on the disc (" + std::to_string(w.missing) +
                                       " listed file(s) missing, first " + w.firstMissing + ")"
                                 : std::string("lists no series (no SERIES record with IMAGE records): "
                                               "open the folder of a series or one of its files instead"));
    if (w.missing)
        w.out.notes.push_back(fileName(dicomdir) + ": " + std::to_string(w.missing) +
                              " file(s) it lists are missing and left out (first " + w.firstMissing + ")");
    if (!w.otherRecords.empty()) {
        std::string what;
        for (const auto& [name, n] : w.otherRecords) what += (what.empty() ? "" : ", ") + std::to_string(n) + " " + name;
        w.out.notes.push_back(fileName(dicomdir) + ": records that are not images left out (" + what + ")");
    }
    // Files beside the index that it does not list (viewers, reports, backup indices): one
    // folder listing, no file opened.
    std::vector<std::string> beside;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(root, fs::directory_options::skip_permission_denied, ec)) {
        std::error_code ec2;
        const std::string n = e.path().filename().string();
        if (e.is_regular_file(ec2) && lower(n) != "dicomdir" && !n.empty() && n[0] != '.') beside.push_back(n);
    }
    std::sort(beside.begin(), beside.end());
    for (const IndexedSeries& s : w.out.series)
        for (const std::string& f : s.files)
            if (fs::path(f).parent_path() == root) beside.erase(std::remove(beside.begin(), beside.end(), fileName(f)), beside.end());
    if (!beside.empty()) {
        std::string names;
        for (std::size_t i = 0; i < beside.size() && i < 4; ++i) names += (i ? ", " : "") + beside[i];
        if (beside.size() > 4) names += ", ...";
        w.out.notes.push_back(std::to_string(beside.size()) + " file(s) beside " + fileName(dicomdir) +
                              " that it does not list were not read (" + names + ")");
    }
    return std::move(w.out);
}

} // namespace halo::io

namespace halo::io {

std::optional<DicomIndex> openDicomIndex(const std::string& path, std::vector<std::string>& notes) {
    const std::string dicomdir = dicomDirOf(path);
    if (dicomdir.empty()) return std::nullopt;
    std::string why;
    auto index = readDicomIndex(dicomdir, &why);
    if (!index) {
        notes.push_back(dicomdir + " was not read as a patient CD's index (" + why + "); its folder was scanned instead");
        return std::nullopt;
    }
    notes.insert(notes.end(), index->notes.begin(), index->notes.end());
    return index;
}

std::vector<DicomSeriesInfo> listIndexedSeries(const DicomIndex& index) {
    std::vector<DicomSeriesInfo> out;
    for (const IndexedSeries& s : index.series) {
        DicomSeriesInfo info = s.info;
        info.slices = static_cast<int>(s.files.size());
        info.files = s.files;
        info.folder = fs::path(s.files.front()).parent_path().string();
        // One header a series for what the index's records do not carry (the image size; the
        // description when the SERIES record has none): the first file that reads.
        for (const std::string& f : s.files) {
            const auto h = readDicomSlice(f, nullptr);
            if (!h) continue;
            info.size = glm::ivec2(h->cols, h->rows);
            if (info.description.empty()) info.description = h->description;
            if (info.patient.empty()) info.patient = h->patient;
            if (info.study.empty()) info.study = h->study;
            if (info.date.empty()) info.date = h->date;
            break;
        }
        out.push_back(std::move(info));
    }
    std::stable_sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.slices > y.slices; });
    return out;
}

std::vector<DicomSlice> indexedSeriesSlices(const DicomIndex& index, const std::string& want, std::string& uid,
                                            std::vector<std::string>& notes) {
    const IndexedSeries* pick = nullptr;
    for (const IndexedSeries& s : index.series)
        if (want.empty() ? (!pick || s.files.size() > pick->files.size()) : s.info.uid == want) pick = &s;
    if (!pick) fail(index.dicomdir, "lists no series with SeriesInstanceUID " + want);
    uid = pick->info.uid;
    std::vector<DicomSlice> slices;
    std::string firstError;
    int unreadable = 0;
    for (const std::string& f : pick->files) {  // the headers of this series only
        std::string err;
        auto s = readDicomSlice(f, &err);
        if (!s) {
            if (unreadable++ == 0) firstError = fileName(f) + ": " + err;
            continue;
        }
        s->uid = uid;  // the index's grouping holds, whatever a copied file's header says
        slices.push_back(std::move(*s));
    }
    if (slices.empty())
        fail(index.dicomdir, "none of the " + std::to_string(pick->files.size()) + " files it lists for series " + uid +
                                 " is a readable DICOM image (" + firstError + ")");
    if (unreadable)
        notes.push_back(std::to_string(unreadable) + " DICOM file(s) skipped as unreadable (" + firstError + ")");
    if (index.series.size() > 1)
        notes.push_back(fileName(index.dicomdir) + " lists " + std::to_string(index.series.size()) + " series; took " +
                        (want.empty() ? "the largest" : "the requested one") + " (" + std::to_string(slices.size()) +
                        " slices" + (slices[0].description.empty() ? std::string() : ", '" + slices[0].description + "'") + ")");
    return slices;
}

} // namespace halo::io
