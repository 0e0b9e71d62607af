#include "SegFiles.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>
#include <dcmtk/dcmfg/fgfracon.h>
#include <dcmtk/dcmfg/fgpixmsr.h>
#include <dcmtk/dcmfg/fgplanor.h>
#include <dcmtk/dcmfg/fgplanpo.h>
#include <dcmtk/dcmfg/fgseg.h>
#include <dcmtk/dcmiod/cielabutil.h>
#include <dcmtk/dcmseg/segdoc.h>
#include <dcmtk/dcmseg/segment.h>
#include <dcmtk/oflog/oflog.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace halo::test {

namespace {

void check(const OFCondition& c, const char* what) {
    if (c.bad()) throw std::runtime_error(std::string("writeSeg: ") + what + ": " + c.text());
}

} // namespace

std::string ds(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

void writeSeg(const std::string& path, const SegSpec& s) {
    OFLog::configure(OFLogger::FATAL_LOG_LEVEL);
    IODGeneralEquipmentModule::EquipmentInfo eq("Halo Studio", "tests", "1", "0.1");
    ContentIdentificationMacro ci("1", "SEG", "halo test segmentation", "Halo^Test");
    DcmSegmentation* raw = nullptr;
    if (s.fractional)
        check(DcmSegmentation::createFractionalSegmentation(raw, Uint16(s.rows), Uint16(s.cols), DcmSegTypes::SFT_PROBABILITY,
                                                            Uint16(s.maxFractional), eq, ci), "create");
    else
        check(DcmSegmentation::createBinarySegmentation(raw, Uint16(s.rows), Uint16(s.cols), eq, ci), "create");
    std::unique_ptr<DcmSegmentation> seg(raw);
    seg->getPatient().setPatientName("Test^Patient");
    seg->getPatient().setPatientID("HALO0001");
    seg->getStudy().setStudyInstanceUID("1.2.3");
    seg->getStudy().setStudyID("1");
    seg->getSeries().setSeriesNumber("99");
    seg->getFrameOfReference().setFrameOfReferenceUID("1.2.3.4.9");

    FGPixelMeasures meas;
    check(meas.setPixelSpacing((ds(s.pixelSpacing.x) + "\\" + ds(s.pixelSpacing.y)).c_str()), "pixel spacing");
    check(meas.setSliceThickness(ds(s.sliceThickness).c_str()), "slice thickness");
    FGPlaneOrientationPatient ori;
    check(ori.setImageOrientationPatient(ds(s.rowDir.x).c_str(), ds(s.rowDir.y).c_str(), ds(s.rowDir.z).c_str(),
                                         ds(s.colDir.x).c_str(), ds(s.colDir.y).c_str(), ds(s.colDir.z).c_str()),
          "orientation");
    check(seg->addForAllFrames(meas), "shared pixel measures");
    check(seg->addForAllFrames(ori), "shared orientation");

    for (const SegSegmentSpec& g : s.segments) {
        DcmSegment* d = nullptr;
        CodeSequenceMacro category("85756007", "SCT", "Tissue"), type("85756007", "SCT", "Tissue");
        check(DcmSegment::create(d, g.label.c_str(), category, type, DcmSegTypes::SAT_MANUAL), "segment");
        if (g.rgb) {
            double L = 0, a = 0, b = 0;
            IODCIELabUtil::rgb2DicomLab(L, a, b, g.rgb->r, g.rgb->g, g.rgb->b);
            check(d->setRecommendedDisplayCIELabValue(Uint16(std::lround(L)), Uint16(std::lround(a)), Uint16(std::lround(b))),
                  "colour");
        }
        Uint16 n = 0;
        check(seg->addSegment(d, n), "add segment");
    }
    IODMultiframeDimensionModule& dims = seg->getDimensions();
    check(dims.addDimensionIndex(DCM_ReferencedSegmentNumber, "1.2.3.4.8", DCM_SegmentIdentificationSequence, "Segment"),
          "dimension");
    check(dims.addDimensionIndex(DCM_ImagePositionPatient, "1.2.3.4.8", DCM_PlanePositionSequence, "Position"),
          "dimension");
    Uint32 n = 0;
    for (const SegFrameSpec& f : s.frames) {
        FGPlanePosPatient pos;
        check(pos.setImagePositionPatient(ds(f.position.x).c_str(), ds(f.position.y).c_str(), ds(f.position.z).c_str()),
              "position");
        FGSegmentation fs;
        check(fs.setReferencedSegmentNumber(Uint16(f.segment)), "frame segment");
        FGFrameContent fc;
        fc.setDimensionIndexValues(Uint32(f.segment), 0);
        fc.setDimensionIndexValues(++n, 1);
        OFVector<FGBase*> groups;
        groups.push_back(&pos);
        groups.push_back(&fs);
        groups.push_back(&fc);
        std::vector<Uint8> px(f.pixels.begin(), f.pixels.end());
        check(seg->addFrame(px.data(), Uint16(f.segment), groups), "frame");
    }
    check(seg->saveFile(path.c_str(), EXS_LittleEndianExplicit), "save");
}

void repackBinaryFrames(const std::string& path, const SegSpec& s) {
    DcmFileFormat ff;
    check(ff.loadFile(path.c_str()), "load for repacking");
    const std::size_t n = std::size_t(s.rows) * s.cols;
    std::vector<Uint8> bits((s.frames.size() * n + 7) / 8 + 1, 0);
    for (std::size_t f = 0; f < s.frames.size(); ++f)
        for (std::size_t p = 0; p < n; ++p)
            if (s.frames[f].pixels[p]) bits[(f * n + p) / 8] |= Uint8(1u << ((f * n + p) % 8));
    std::size_t len = (s.frames.size() * n + 7) / 8;
    len += len % 2;
    check(ff.getDataset()->putAndInsertUint8Array(DCM_PixelData, bits.data(), static_cast<unsigned long>(len)), "pixel data");
    check(ff.saveFile(path.c_str(), EXS_LittleEndianExplicit), "save repacked");
}

} // namespace halo::test
