// halo_fuzz_seeds OUT: writes small valid files of each format into OUT/<fuzzer>/ as seeds.
// The detached ones refer to data.raw (4096 bytes) and s1..s4 (1024 bytes), which every
// harness creates beside its input.
#include "SegFiles.h"
#include "TestFiles.h"

#include <cstdio>
#include <filesystem>

using namespace halo::test;

namespace {
std::string dir;
void seed(const std::string& fuzzer, const std::string& name, const std::string& bytes) {
    std::filesystem::create_directories(dir + "/" + fuzzer);
    writeFile(dir + "/" + fuzzer + "/" + name, bytes);
}
} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: halo_fuzz_seeds OUT\n");
        return 2;
    }
    dir = argv[1];
    const glm::ivec3 d(4, 3, 2);
    const std::string u8 = bytesOf(ramp<std::uint8_t>(d));
    const std::string i16 = bytesOf(ramp<std::int16_t>(d));
    const std::string i16be = bytesOfSwapped(ramp<std::int16_t>(d));
    // NRRD
    const std::string h = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\n";
    seed("nrrd", "raw", h + "spacings: 1 1 2\nencoding: raw\n\n" + u8);
    seed("nrrd", "gzip", "NRRD0005\ntype: short\ndimension: 3\nsizes: 4 3 2\nendian: big\nencoding: gzip\n"
                         "space: RAS\nspace directions: (1,0,0) (0,0.5,0.5) (0,-1,1)\nspace origin: (1,2,3)\n\n" + gzipBytes(i16be));
    seed("nrrd", "detached", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 16 16 16\nencoding: raw\ndata file: data.raw\n");
    seed("nrrd", "list", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 32 32 4\nencoding: raw\nline skip: 0\ndata file: LIST\ns1\ns2\ns3\ns4\n");
    seed("nrrd", "pattern", "NRRD0004\ntype: short\ndimension: 3\nsizes: 16 16 8\nendian: little\nencoding: raw\nbyte skip: -1\ndata file: s%d 1 4 1 2\n");
    seed("nrrd", "2d", "NRRD0004\ntype: float\ndimension: 2\nsizes: 2 3\nendian: little\nencoding: raw\n\n" + std::string(24, '\0'));
    // NIfTI
    NiftiSpec n;
    n.dims = d;
    n.sformCode = 1;
    seed("nifti", "a.nii", niftiHeader(n) + u8);
    n.sformCode = 0;
    n.qformCode = 1;
    n.quat[2] = 0.7071;
    n.datatype = 4;
    n.bitpix = 16;
    n.slope = 2;
    n.inter = -5;
    seed("nifti", "b.nii.gz", gzipBytes(niftiHeader(n) + i16));
    n.version = 2;
    seed("nifti", "c.nii", niftiHeader(n) + i16);
    {
        // Analyze 7.5 as the harness reads it: 348 header bytes without magic, then the image.
        NiftiSpec an = n;
        an.version = 1;
        an.voxOffset = 0;
        std::string a = niftiHeader(an).substr(0, 348);
        std::fill(a.begin() + 344, a.end(), '\0');
        seed("nifti", "d-analyze.nii", a + i16);
    }
    // MetaImage
    const std::string m = "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpacing = 1 1 2\n"
                          "TransformMatrix = 1 0 0 0 -1 0 0 0 1\nElementType = MET_UCHAR\n";
    seed("metaimage", "local", m + "ElementDataFile = LOCAL\n" + u8);
    seed("metaimage", "zlib", m + "CompressedData = True\nCompressedDataSize = " + std::to_string(zlibBytes(u8).size()) +
                                  "\nElementDataFile = LOCAL\n" + zlibBytes(u8));
    seed("metaimage", "detached", "NDims = 3\nDimSize = 16 16 8\nElementType = MET_SHORT\nElementByteOrderMSB = True\n"
                                  "HeaderSize = -1\nElementDataFile = data.raw\n");
    seed("metaimage", "list", "NDims = 3\nDimSize = 32 32 4\nElementType = MET_UCHAR\nElementDataFile = LIST 2\ns1\ns2\ns3\ns4\n");
    // Voreen
    seed("voreen", "dat", "ObjectFileName:\tdata.raw\nResolution:\t16 16 8\nSliceThickness:\t1 1 2\nFormat:\t\tUSHORT\nObjectModel:\tI\n");
    seed("voreen", "vvd", "<?xml version=\"1.0\" ?><VoreenData version=\"1\"><Volumes><Volume>"
                          "<RawData filename=\"data.raw\" format=\"uint8\" x=\"16\" y=\"16\" z=\"16\" />"
                          "<MetaData><MetaItem name=\"Spacing\" type=\"Vec3MetaData\"><value x=\"1\" y=\"1\" z=\"2\" /></MetaItem>"
                          "<MetaItem name=\"Offset\" type=\"Vec3MetaData\"><value x=\"-1\" y=\"0\" z=\"0\" /></MetaItem>"
                          "</MetaData></Volume></Volumes></VoreenData>");
    // raw / VolVis: first line is the file name
    seed("raw", "u8", "v_4x3x2_uint8.raw\n" + u8);
    seed("raw", "i16be", "v_4x3x2_int16_be.raw\n" + i16be);
    const std::uint16_t vd[3] = {4, 3, 2};
    seed("raw", "volvis", "t.dat\n" + std::string(reinterpret_cast<const char*>(vd), 6) + i16);
    // Transfer functions: the first byte picks the format (TransferFunctionFormat: 0 presets.xml,
    // 1 .vp, 2 .vp.json, 3 ParaView JSON).
    seed("transfer_function", "xml", std::string(1, '\0') + "<MRML><VolumeProperty name=\"a\" shade=\"1\" ambient=\"0.1\" "
         "scalarOpacity=\"4 -1000 0 700 1\" gradientOpacity=\"4 0 1 255 0.5\" colorTransfer=\"8 -1000 0 0 0 700 1 1 1\"/></MRML>");
    seed("transfer_function", "vp", std::string(1, '\1') + "1\n1\n0.9\n0.1\n0.2\n10\n4 0 0 1 1\n4 0 1 255 1\n8 0 0 0 0 1 1 1 1\n");
    seed("transfer_function", "vpjson", std::string(1, '\2') + R"({"volumeProperties":[{"components":[{"shade":true,
        "lighting":{"ambient":0.1,"diffuse":0.9,"specular":0.2,"specularPower":10},
        "scalarOpacity":{"points":[{"x":0,"y":0,"midpoint":0.5,"sharpness":0}]},
        "rgbTransferFunction":{"points":[{"x":0,"color":[1,0,0]}]}}]}]})");
    seed("transfer_function", "paraview", std::string(1, '\3') + R"([{"Name":"m","ColorSpace":"Lab","NanColor":[1,0,0],
        "RGBPoints":[0,0,0,0,1,1,1,1],"Points":[0,0,0.5,0,1,1,0.5,0]}])");
    // DICOM
    std::filesystem::create_directories(dir + "/dicom");
    DicomSliceSpec s;
    s.intercept = "-1024";
    writeDicomSlice(dir + "/dicom/slice.dcm", s, std::vector<std::uint16_t>(static_cast<std::size_t>(s.rows) * s.cols, 700));
    // A DICOM SEG of two segments on the fuzz_dicom scan's grid (8 x 6 x 10, coronal).
    SegSpec seg;
    seg.rowDir = {1, 0, 0};
    seg.colDir = {0, 0, -1};
    seg.segments = {{"One", glm::dvec3(1, 0.5, 0)}, {"Two", std::nullopt}};
    for (int k = 2; k < 6; ++k) {
        SegFrameSpec f;
        f.segment = 1 + k % 2;
        f.position = glm::dvec3(10, 20 + 2 * k, 30);
        for (int p = 0; p < seg.rows * seg.cols; ++p) f.pixels.push_back(std::uint8_t((p + k) % 3 == 0));
        seg.frames.push_back(f);
    }
    writeSeg(dir + "/dicom/seg.dcm", seg);
    return 0;
}
