// Patient CDs read from their DICOMDIR (render/io/src/io/DicomDir.cpp): the shared MR series made
// into a CD with non-image files beside the index lists and loads from the index, reading one
// header a series (every other file of the series is damaged while it lists); an index that
// lists no series is refused naming it; a folder scan finds a series below a top that holds
// other DICOM files; a CD of 5000 files lists from its index, timed.
#include "TestFiles.h"

#include "halo/Error.h"
#include "halo/VolumeIO.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdicdir.h>
#include <dcmtk/dcmdata/dctk.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace halo;
using namespace halo::test;

namespace {

const std::string kMr = std::string(HALO_SHARED_DATA) + "/dicom_series_mr";

std::vector<std::string> sharedSlices() {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(kMr))
        if (e.path().extension() == ".dcm") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

#ifdef HALO_DCMMKDIR
void makeDicomdir(const std::string& root) {
    const std::string cmd = std::string(HALO_DCMMKDIR) + " -q +I +r +id " + root + " --output-file " + root + "/DICOMDIR";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
}
#endif

// A DICOM file that is not an image: a report's attributes and no pixel data.
void writeReport(const std::string& path) {
    DcmFileFormat ff;
    DcmDataset* d = ff.getDataset();
    d->putAndInsertString(DCM_SOPClassUID, UID_BasicTextSRStorage);
    d->putAndInsertString(DCM_SOPInstanceUID, "1.2.3.999.1");
    d->putAndInsertString(DCM_Modality, "SR");
    d->putAndInsertString(DCM_PatientName, "Test^Patient");
    d->putAndInsertString(DCM_SeriesInstanceUID, "1.2.3.999");
    ASSERT_TRUE(ff.saveFile(path.c_str(), EXS_LittleEndianExplicit).good()) << path;
}

// A Basic Text SR report of the MR's patient and study, complete enough for dcmmkdir to index it
// (an SR DOCUMENT record in the series of its own).
void writeIndexedReport(const std::string& path, const std::string& mrSlice) {
    DcmFileFormat mr;
    ASSERT_TRUE(mr.loadFile(mrSlice.c_str()).good());
    OFString name, id, study;
    mr.getDataset()->findAndGetOFString(DCM_PatientName, name);
    mr.getDataset()->findAndGetOFString(DCM_PatientID, id);
    mr.getDataset()->findAndGetOFString(DCM_StudyInstanceUID, study);
    DcmFileFormat ff;
    DcmDataset* d = ff.getDataset();
    d->putAndInsertString(DCM_SOPClassUID, UID_BasicTextSRStorage);
    d->putAndInsertString(DCM_SOPInstanceUID, "1.2.826.0.1.3680043.10.543.999.1");
    d->putAndInsertString(DCM_Modality, "SR");
    d->putAndInsertString(DCM_PatientName, name.c_str());
    d->putAndInsertString(DCM_PatientID, id.c_str());
    d->putAndInsertString(DCM_StudyInstanceUID, study.c_str());
    d->putAndInsertString(DCM_SeriesInstanceUID, "1.2.826.0.1.3680043.10.543.999");
    d->putAndInsertString(DCM_SeriesNumber, "99");
    d->putAndInsertString(DCM_InstanceNumber, "1");
    d->putAndInsertString(DCM_CompletionFlag, "COMPLETE");
    d->putAndInsertString(DCM_VerificationFlag, "UNVERIFIED");
    d->putAndInsertString(DCM_ContentDate, "20220407");
    d->putAndInsertString(DCM_ContentTime, "120000");
    d->putAndInsertString(DCM_ValueType, "CONTAINER");
    d->putAndInsertString(DCM_ContinuityOfContent, "SEPARATE");
    DcmItem* code = nullptr;
    ASSERT_TRUE(d->findOrCreateSequenceItem(DCM_ConceptNameCodeSequence, code).good());
    code->putAndInsertString(DCM_CodeValue, "11528-7");
    code->putAndInsertString(DCM_CodingSchemeDesignator, "LN");
    code->putAndInsertString(DCM_CodeMeaning, "Radiology Report");
    ASSERT_TRUE(ff.saveFile(path.c_str(), EXS_LittleEndianExplicit).good()) << path;
}

bool hasNote(const std::vector<std::string>& notes, const std::string& part) {
    return std::any_of(notes.begin(), notes.end(), [&](const std::string& n) { return n.find(part) != std::string::npos; });
}

} // namespace

// The shared MR series copied into PATIENT/STUDY/SERIES folders with a DICOMDIR by dcmmkdir, and
// beside the DICOMDIR what CDs carry: a backup index, a report, a viewer's files; and a report
// the index lists (an SR DOCUMENT record). The DICOMDIR (and the CD's folder) lists the one image
// series with its 35 slices and notes what it left out; damaging every file of the
// series but the first leaves the listing as it was (it reads one header); the series loads from
// the CD with the voxels of the shared folder, bit for bit (metric: bytes differing; bound 0).
TEST(DicomDir, SharedMrCdListsFromItsIndex) {
    if (!fs::exists(kMr)) GTEST_SKIP() << "shared data not found: " << kMr;
#ifndef HALO_DCMMKDIR
    GTEST_SKIP() << "dcmmkdir not found (Debian package dcmtk, in .ci/packages-io.txt)";
#else
    TempDir t("cdmr");
    const std::string root = t.file("CD"), series = root + "/PAT00001/STU00001/SER00001";
    fs::create_directories(series);
    const auto slices = sharedSlices();
    ASSERT_EQ(slices.size(), 35u);
    for (std::size_t k = 0; k < slices.size(); ++k) {
        char name[16];
        std::snprintf(name, sizeof name, "/IM%05zu", k + 1);
        fs::copy_file(slices[k], series + name);
    }
    fs::create_directories(root + "/PAT00001/STU00001/SER00002");
    writeIndexedReport(root + "/PAT00001/STU00001/SER00002/SR00001", slices[0]);
    makeDicomdir(root);
    fs::copy_file(root + "/DICOMDIR", root + "/DICOMDIR.BAK");  // a DICOM file without pixel data
    writeReport(root + "/REPORT.DCM");
    writeFile(root + "/AUTORUN.INF", "[autorun]\nopen=viewer.exe\n");
    writeFile(root + "/VIEWER.EXE", std::string(4096, '\x90'));
    for (const std::string& open : {root + "/DICOMDIR", root}) {
        std::vector<std::string> notes;
        const auto list = listDicomSeries(open, &notes);
        ASSERT_EQ(list.size(), 1u) << open;
        EXPECT_EQ(list[0].slices, 35);
        EXPECT_EQ(list[0].size, glm::ivec2(256, 256));
        EXPECT_EQ(list[0].modality, "MR");
        EXPECT_EQ(list[0].files.size(), 35u);
        EXPECT_TRUE(hasNote(notes, "4 file(s) beside DICOMDIR that it does not list were not read")) << open;
        EXPECT_TRUE(hasNote(notes, "records that are not images left out (1 SR DOCUMENT)")) << open;
        for (const auto& n : notes) std::printf("[note] %s\n", n.c_str());
    }
    const auto listed = listDicomSeries(root + "/DICOMDIR");
    // Every file but the one the listing reads is damaged (kept aside and put back after).
    std::vector<std::string> kept;
    for (std::size_t k = 1; k < listed[0].files.size(); ++k) {
        kept.push_back(readFile(listed[0].files[k]));
        writeFile(listed[0].files[k], "damaged: not DICOM at all");
    }
    const auto blind = listDicomSeries(root + "/DICOMDIR");
    ASSERT_EQ(blind.size(), 1u);
    EXPECT_EQ(blind[0].slices, 35);
    EXPECT_EQ(blind[0].size, glm::ivec2(256, 256));
    EXPECT_EQ(blind[0].description, listed[0].description);
    for (std::size_t k = 1; k < listed[0].files.size(); ++k) writeFile(listed[0].files[k], kept[k - 1]);
    VolumeInfo info;
    const Volume fromCd = loadVolume(root + "/DICOMDIR", {}, &info), direct = loadVolume(kMr);
    ASSERT_EQ(fromCd.dims(), direct.dims());
    ASSERT_EQ(fromCd.byteSize(), direct.byteSize());
    EXPECT_EQ(std::memcmp(fromCd.data(), direct.data(), direct.byteSize()), 0);
    EXPECT_EQ(fromCd.direction(), direct.direction());
    EXPECT_TRUE(hasNote(info.notes, "beside DICOMDIR")) << "loading notes the files left out too";
    EXPECT_TRUE(readFile(root + "/DICOMDIR") == readFile(root + "/DICOMDIR.BAK")) << "the index was rewritten";
#endif
}

// A DICOMDIR with no records (written by DCMTK as a new, empty index) is refused, opened as the
// file or through its folder, with an InputError that names it and says it lists no series,
// though a series lies beside it; a file named DICOMDIR that is no index falls back to a scan.
TEST(DicomDir, EmptyIndexIsRefused) {
    TempDir t("cdempty");
    const std::string dicomdir = t.file("DICOMDIR");
    {
        DcmDicomDir empty(OFFilename(dicomdir.c_str()), "EMPTY");
        ASSERT_TRUE(empty.write().good());
    }
    fs::create_directories(t.file("S1"));
    for (int k = 0; k < 3; ++k) {
        DicomSliceSpec s;
        s.position = {0, 0, 2.0 * k};
        s.instance = k + 1;
        writeDicomSlice(t.file("S1/IM" + std::to_string(k)), s, std::vector<std::uint16_t>(48, std::uint16_t(k)));
    }
    for (const std::string& open : {dicomdir, t.path().string()}) {
        try {
            listDicomSeries(open);
            ADD_FAILURE() << open << ": an empty DICOMDIR was listed";
        } catch (const InputError& e) {
            const std::string m = e.what();
            EXPECT_EQ(m.rfind(dicomdir + ": ", 0), 0u) << m;
            EXPECT_NE(m.find("lists no series"), std::string::npos) << m;
        }
        EXPECT_THROW(loadVolume(open), InputError);
    }
    writeFile(dicomdir, "not a real DICOMDIR");
    std::vector<std::string> notes;
    const auto list = listDicomSeries(dicomdir, &notes);
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].slices, 3);
    EXPECT_TRUE(hasNote(notes, "its folder was scanned instead"));
    EXPECT_EQ(readFile(dicomdir), "not a real DICOMDIR");
}

// A folder without a DICOMDIR whose top holds DICOM files that are not images (an index copied
// under another name, a report) scans its sub-folders all the same.
TEST(DicomDir, FolderScanRecursesWhateverLiesAtTheTop) {
    TempDir t("cdscan");
    writeReport(t.file("REPORT.DCM"));
    writeFile(t.file("readme.txt"), "viewer");
    fs::create_directories(t.file("A/B"));
    for (int k = 0; k < 4; ++k) {
        DicomSliceSpec s;
        s.position = {0, 0, 1.5 * k};
        s.instance = k + 1;
        writeDicomSlice(t.file("A/B/IM" + std::to_string(k)), s, std::vector<std::uint16_t>(48, std::uint16_t(10 * k)));
    }
    const auto list = listDicomSeries(t.path().string());
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].slices, 4);
    EXPECT_EQ(loadVolume(t.path().string()).dims(), glm::ivec3(6, 8, 4));
}

// A CD of 5000 files: the shared series' 35 slices copied 143 times (5005 files) and renumbered
// into 20 series (new Series/SOP Instance UIDs, InstanceNumbers, SeriesNumbers), indexed by
// dcmmkdir. It lists from its index (20 series, their file counts) and the time is printed;
// metric: the index listing's time against a scan of the same tree's headers (bound: at most
// half; the index reads 20 headers, the scan 5005).
TEST(DicomDir, FiveThousandFileCdListsFromItsIndex) {
    if (!fs::exists(kMr)) GTEST_SKIP() << "shared data not found: " << kMr;
#ifndef HALO_DCMMKDIR
    GTEST_SKIP() << "dcmmkdir not found (Debian package dcmtk, in .ci/packages-io.txt)";
#else
    using Clock = std::chrono::steady_clock;
    auto seconds = [](Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); };
    TempDir t("cd5000");
    const std::string root = t.file("CD");
    std::vector<std::unique_ptr<DcmFileFormat>> src;
    for (const auto& f : sharedSlices()) {
        src.push_back(std::make_unique<DcmFileFormat>());
        ASSERT_TRUE(src.back()->loadFile(f.c_str()).good()) << f;
    }
    constexpr int kFiles = 5005, kSeries = 20;
    std::vector<int> perSeries(kSeries, 0);
    const auto made = Clock::now();
    for (int n = 0; n < kFiles; ++n) {
        const int s = n % kSeries, i = perSeries[s]++;
        char folder[64], file[96], uid[64];
        std::snprintf(folder, sizeof folder, "%s/PAT00001/STU00001/SER%05d", root.c_str(), s + 1);
        if (i == 0) fs::create_directories(folder);
        std::snprintf(file, sizeof file, "%s/IM%05d", folder, i + 1);
        DcmDataset* d = src[std::size_t(n) % src.size()]->getDataset();
        std::snprintf(uid, sizeof uid, "1.2.826.0.1.3680043.10.543.%d", s + 1);
        d->putAndInsertString(DCM_SeriesInstanceUID, uid);
        d->putAndInsertString(DCM_SeriesNumber, std::to_string(s + 1).c_str());
        d->putAndInsertString(DCM_SeriesDescription, ("copy " + std::to_string(s + 1)).c_str());
        d->putAndInsertString(DCM_InstanceNumber, std::to_string(i + 1).c_str());
        std::snprintf(uid, sizeof uid, "1.2.826.0.1.3680043.10.543.%d.%d", s + 1, i + 1);
        d->putAndInsertString(DCM_SOPInstanceUID, uid);
        DcmMetaInfo* m = src[std::size_t(n) % src.size()]->getMetaInfo();
        m->putAndInsertString(DCM_MediaStorageSOPInstanceUID, uid);
        ASSERT_TRUE(src[std::size_t(n) % src.size()]->saveFile(file, EXS_LittleEndianExplicit).good()) << file;
    }
    const double writing = seconds(made);
    const auto indexed = Clock::now();
    makeDicomdir(root);
    const double indexing = seconds(indexed);
    const auto listed = Clock::now();
    const auto list = listDicomSeries(root + "/DICOMDIR");
    const double fromIndex = seconds(listed);
    ASSERT_EQ(list.size(), std::size_t(kSeries));
    int total = 0;
    for (const auto& s : list) {
        total += s.slices;
        EXPECT_EQ(s.size, glm::ivec2(256, 256));
    }
    EXPECT_EQ(total, kFiles);
    EXPECT_EQ(list[0].slices, 251);  // 5005 = 20 x 250 + 5: the first five hold one more
    const auto scanned = Clock::now();
    const auto scan = listDicomSeries(root + "/PAT00001");  // no DICOMDIR there: every header
    const double byScan = seconds(scanned);
    EXPECT_EQ(scan.size(), std::size_t(kSeries));
    std::printf("[timing] %d files: written in %.2f s, dcmmkdir %.2f s; listed from the DICOMDIR in %.3f s, "
                "by scanning every header in %.3f s\n", kFiles, writing, indexing, fromIndex, byScan);
    EXPECT_LT(fromIndex, 0.5 * byScan);
#endif
}
