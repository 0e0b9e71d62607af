// A corpus of malformed files, generated here: each must give an InputError naming the file,
// quickly, without a large allocation (the address space is capped while each case runs).
#include "TestFiles.h"

#include "halo/Error.h"
#include "halo/VolumeIO.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <functional>

#include <sys/resource.h>

using namespace halo;
using namespace halo::test;

namespace {

struct Case {
    std::string name;
    /// Writes the files into the folder and returns the path to open.
    std::function<std::string(const TempDir&)> make;
    /// Text the message must hold besides the opened file's name (may be empty).
    std::string expect;
    /// Name that the message must hold instead of the opened path's file name.
    std::string names;
};

const glm::ivec3 D(4, 3, 2);

std::string head(const std::string& type, const std::string& sizes, const std::string& extra) {
    return "NRRD0004\ntype: " + type + "\ndimension: 3\nsizes: " + sizes + "\n" + extra;
}
std::string bytes(std::size_t n, char c = 7) { return std::string(n, c); }

std::string put(const TempDir& t, const std::string& name, const std::string& content) {
    writeFile(t.file(name), content);
    return t.file(name);
}

std::string nifti(const NiftiSpec& s, std::size_t dataBytes) { return niftiHeader(s) + bytes(dataBytes); }

template <class T> void set(std::string& h, std::size_t off, T v) { std::memcpy(h.data() + off, &v, sizeof(T)); }

std::string mhaHead(const std::string& extra) {
    return "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\n" + extra;
}

std::string dicomFolder(const TempDir& t, const std::string& name, const std::vector<DicomSliceSpec>& slices) {
    const std::string dir = t.sub(name);
    int n = 0;
    for (const auto& s : slices)
        writeDicomSlice(dir + "/s" + std::to_string(n++) + ".dcm", s,
                        std::vector<std::uint16_t>(static_cast<std::size_t>(s.rows) * s.cols, 5));
    return dir;
}

std::vector<Case> corpus() {
    std::vector<Case> c;
    const std::string raw24 = bytes(24);
    // ---- NRRD ----
    c.push_back({"nrrd_empty", [](const TempDir& t) { return put(t, "empty.nrrd", ""); }, "", ""});
    c.push_back({"nrrd_bad_magic", [](const TempDir& t) { return put(t, "magic.nrrd", "NRRX0004\ntype: uchar\n\n"); }, "NRRD", ""});
    c.push_back({"nrrd_truncated_raw", [](const TempDir& t) {
                     return put(t, "trunc.nrrd", head("uchar", "4 3 2", "encoding: raw\n\n") + bytes(10));
                 }, "holds", ""});
    c.push_back({"nrrd_dims_overflow", [](const TempDir& t) {
                     return put(t, "overflow.nrrd", head("float", "4294967296 4294967296 4294967296", "encoding: raw\nendian: little\n\n") + bytes(16));
                 }, "", ""});
    c.push_back({"nrrd_terabytes", [](const TempDir& t) {
                     return put(t, "tera.nrrd", head("double", "100000 100000 100000", "encoding: raw\nendian: little\n\n") + bytes(64));
                 }, "", ""});
    c.push_back({"nrrd_product_wraps_64bit", [](const TempDir& t) {
                     return put(t, "wrap.nrrd", head("uchar", "2147483647 2147483647 2147483647", "encoding: raw\n\n") + bytes(64));
                 }, "", ""});
    c.push_back({"nrrd_negative_spacing", [raw24](const TempDir& t) {
                     return put(t, "neg.nrrd", head("uchar", "4 3 2", "spacings: -1 1 1\nencoding: raw\n\n") + raw24);
                 }, "spacing", ""});
    c.push_back({"nrrd_nan_spacing", [raw24](const TempDir& t) {
                     return put(t, "nan.nrrd", head("uchar", "4 3 2", "spacings: nan 1 1\nencoding: raw\n\n") + raw24);
                 }, "spacing", ""});
    c.push_back({"nrrd_bad_gzip", [](const TempDir& t) {
                     return put(t, "badgz.nrrd", head("uchar", "4 3 2", "encoding: gzip\n\n") + "\x1f\x8b\x08\x00garbage-not-deflate-data!!");
                 }, "", ""});
    c.push_back({"nrrd_corrupt_deflate", [](const TempDir& t) {
                     std::string gz = gzipBytes(std::string(5000, 1) + bytes(5000, 2));
                     for (std::size_t i = 12; i < gz.size() - 8; ++i) gz[i] = static_cast<char>(gz[i] ^ 0xa5);
                     return put(t, "corrupt.nrrd", head("uchar", "100 100 1", "encoding: gzip\n\n") + gz);
                 }, "compressed", ""});
    c.push_back({"nrrd_truncated_gzip", [](const TempDir& t) {
                     const std::string gz = gzipBytes(bytes(20000, 3) + std::string(20000, 9));
                     return put(t, "cutgz.nrrd", head("uchar", "100 100 4", "encoding: gzip\n\n") + gz.substr(0, gz.size() / 2));
                 }, "truncated", ""});
    c.push_back({"nrrd_gzip_claims_too_much", [](const TempDir& t) {
                     return put(t, "bomb.nrrd", head("uchar", "4096 4096 4096", "encoding: gzip\n\n") + gzipBytes(bytes(1000)));
                 }, "cannot hold", ""});
    c.push_back({"nrrd_missing_data_file", [](const TempDir& t) {
                     return put(t, "missing.nhdr", head("uchar", "4 3 2", "encoding: raw\ndata file: nothere.raw\n"));
                 }, "missing", ""});
    c.push_back({"nrrd_pattern_missing_file", [](const TempDir& t) {
                     writeFile(t.file("sl1"), bytes(12));
                     return put(t, "pattern.nhdr", head("uchar", "4 3 2", "encoding: raw\ndata file: sl%d 1 2 1\n"));
                 }, "missing", ""});
    c.push_back({"nrrd_pattern_step_zero", [](const TempDir& t) {
                     return put(t, "step0.nhdr", head("uchar", "4 3 2", "encoding: raw\ndata file: sl%d 1 2 0\n"));
                 }, "step", ""});
    c.push_back({"nrrd_pattern_format_attack", [](const TempDir& t) {
                     return put(t, "fmt.nhdr", head("uchar", "4 3 2", "encoding: raw\ndata file: sl%s%n 1 2 1\n"));
                 }, "%d", ""});
    c.push_back({"nrrd_pattern_billion_files", [](const TempDir& t) {
                     return put(t, "billion.nhdr", head("uchar", "4 3 2", "encoding: raw\ndata file: sl%d 1 1000000000 1\n"));
                 }, "million", ""});
    c.push_back({"nrrd_list_empty", [](const TempDir& t) {
                     return put(t, "list.nhdr", head("uchar", "4 3 2", "encoding: raw\ndata file: LIST\n"));
                 }, "LIST", ""});
    c.push_back({"nrrd_unknown_type", [raw24](const TempDir& t) {
                     return put(t, "type.nrrd", head("complex", "4 3 2", "encoding: raw\n\n") + raw24);
                 }, "type", ""});
    c.push_back({"nrrd_sizes_count_mismatch", [raw24](const TempDir& t) {
                     return put(t, "count.nrrd", head("uchar", "4 3", "encoding: raw\n\n") + raw24);
                 }, "sizes", ""});
    c.push_back({"nrrd_zero_size", [](const TempDir& t) {
                     return put(t, "zero.nrrd", head("uchar", "0 3 2", "encoding: raw\n\n"));
                 }, "size", ""});
    c.push_back({"nrrd_parallel_directions", [raw24](const TempDir& t) {
                     return put(t, "par.nrrd", head("uchar", "4 3 2", "space: LPS\nspace directions: (1,0,0) (2,0,0) (0,0,1)\nencoding: raw\n\n") + raw24);
                 }, "parallel", ""});
    c.push_back({"nrrd_vector_axis", [](const TempDir& t) {
                     return put(t, "vec.nrrd", "NRRD0004\ntype: uchar\ndimension: 4\nsizes: 3 4 3 2\nspace: LPS\n"
                                               "space directions: none (1,0,0) (0,1,0) (0,0,1)\nencoding: raw\n\n" + bytes(72));
                 }, "not spatial", ""});
    c.push_back({"nrrd_bzip2", [raw24](const TempDir& t) {
                     return put(t, "bz.nrrd", head("uchar", "4 3 2", "encoding: bzip2\n\n") + raw24);
                 }, "encoding", ""});
    c.push_back({"nrrd_no_blank_line", [](const TempDir& t) {
                     return put(t, "noblank.nrrd", head("uchar", "4 3 2", "encoding: raw"));
                 }, "blank line", ""});
    c.push_back({"nrrd_data_file_is_folder", [](const TempDir& t) {
                     t.sub("adir");
                     return put(t, "dir.nhdr", head("uchar", "4 3 2", "encoding: raw\ndata file: adir\n"));
                 }, "regular", ""});
    c.push_back({"nrrd_binary_header", [](const TempDir& t) {
                     return put(t, "bin.nrrd", std::string("NRRD0004\ntype: uc\0har\n", 23) + bytes(100, 0));
                 }, "binary", ""});
    c.push_back({"nrrd_byte_skip_past_end", [raw24](const TempDir& t) {
                     writeFile(t.file("d.raw"), raw24);
                     return put(t, "skip.nhdr", head("uchar", "4 3 2", "encoding: raw\nbyte skip: 100\ndata file: d.raw\n"));
                 }, "holds", ""});
    c.push_back({"nrrd_missing_endian", [](const TempDir& t) {
                     return put(t, "endian.nrrd", head("short", "4 3 2", "encoding: raw\n\n") + bytes(48));
                 }, "endian", ""});
    // ---- NIfTI ----
    c.push_back({"nifti_too_short", [](const TempDir& t) { return put(t, "short.nii", bytes(100)); }, "short", ""});
    c.push_back({"nifti_bad_sizeof_hdr", [](const TempDir& t) {
                     std::string h = niftiHeader({});
                     set<std::int32_t>(h, 0, 123);
                     return put(t, "sizeof.nii", h + bytes(24));
                 }, "NIfTI", ""});
    c.push_back({"nifti_bad_magic", [](const TempDir& t) {
                     std::string h = niftiHeader({});
                     std::memcpy(h.data() + 344, "xxxx", 4);
                     return put(t, "magic.nii", h + bytes(24));
                 }, "magic", ""});
    c.push_back({"nifti_cifti", [](const TempDir& t) {
                     NiftiSpec s;
                     s.version = 2;
                     std::string h = niftiHeader(s);
                     set<std::int32_t>(h, 504, 3006);  // NIFTI_INTENT_CONNECTIVITY_DENSE_SERIES
                     return put(t, "cifti.dtseries.nii", h + bytes(24));
                 }, "CIFTI", ""});
    c.push_back({"nifti_matrix_on_axis5", [](const TempDir& t) {
                     NiftiSpec s;
                     s.dims = {1, 1, 1};
                     std::string h = niftiHeader(s);
                     set<std::int16_t>(h, 40, 5);
                     set<std::int16_t>(h, 50, 24);  // dim[5]
                     return put(t, "matrix.nii", h + bytes(24));
                 }, "no 3D volume", ""});
    c.push_back({"nifti_truncated_data", [](const TempDir& t) { return put(t, "trunc.nii", nifti({}, 10)); }, "holds", ""});
    c.push_back({"nifti_negative_dim", [](const TempDir& t) {
                     NiftiSpec s;
                     s.dims = {-5, 3, 2};
                     return put(t, "negdim.nii", nifti(s, 24));
                 }, "dimensions", ""});
    c.push_back({"nifti2_dims_overflow", [](const TempDir& t) {
                     NiftiSpec s;
                     s.version = 2;
                     std::string h = niftiHeader(s);
                     for (int i = 1; i <= 3; ++i) set<std::int64_t>(h, 16 + 8 * i, std::int64_t(1) << 40);
                     return put(t, "overflow2.nii", h + bytes(24));
                 }, "", ""});
    c.push_back({"nifti2_terabytes", [](const TempDir& t) {
                     NiftiSpec s;
                     s.version = 2;
                     s.datatype = 16;
                     s.bitpix = 32;
                     std::string h = niftiHeader(s);
                     for (int i = 1; i <= 3; ++i) set<std::int64_t>(h, 16 + 8 * i, 100000);
                     return put(t, "tera2.nii", h + bytes(24));
                 }, "", ""});
    c.push_back({"nifti_nan_pixdim", [](const TempDir& t) {
                     NiftiSpec s;
                     s.pixdim = {std::nan(""), 1, 1};
                     return put(t, "nanpix.nii", nifti(s, 24));
                 }, "pixdim", ""});
    c.push_back({"nifti_negative_pixdim", [](const TempDir& t) {
                     NiftiSpec s;
                     s.pixdim = {1, -2, 1};
                     return put(t, "negpix.nii", nifti(s, 24));
                 }, "pixdim", ""});
    c.push_back({"nifti_complex_type", [](const TempDir& t) {
                     NiftiSpec s;
                     s.datatype = 32;
                     return put(t, "complex.nii", nifti(s, 200));
                 }, "datatype", ""});
    c.push_back({"nifti_gz_bad_stream", [](const TempDir& t) {
                     std::string gz = gzipBytes(niftiHeader({}) + bytes(24));
                     for (std::size_t i = 20; i < gz.size(); ++i) gz[i] = static_cast<char>(gz[i] ^ 0x5a);
                     return put(t, "bad.nii.gz", gz);
                 }, "", ""});
    c.push_back({"nifti_gz_truncated", [](const TempDir& t) {
                     NiftiSpec s;
                     s.dims = {64, 64, 64};
                     std::string gz = gzipBytes(niftiHeader(s) + std::string(64 * 64 * 64, 1));
                     return put(t, "cut.nii.gz", gz.substr(0, gz.size() - 40));
                 }, "", ""});
    c.push_back({"nifti_vox_offset_in_header", [](const TempDir& t) {
                     NiftiSpec s;
                     s.voxOffset = 100;
                     return put(t, "voxoff.nii", nifti(s, 24));
                 }, "vox_offset", ""});
    c.push_back({"nifti_nan_sform", [](const TempDir& t) {
                     NiftiSpec s;
                     s.sformCode = 1;
                     s.srow[0][0] = std::nan("");
                     return put(t, "nansform.nii", nifti(s, 24));
                 }, "direction", ""});
    // ---- MetaImage ----
    c.push_back({"mha_truncated_local", [](const TempDir& t) {
                     return put(t, "trunc.mha", mhaHead("ElementDataFile = LOCAL\n") + bytes(5));
                 }, "holds", ""});
    c.push_back({"mha_bad_zlib", [](const TempDir& t) {
                     return put(t, "badz.mha", mhaHead("CompressedData = True\nElementDataFile = LOCAL\n") + "\x78\x9c" + bytes(30, 0x55));
                 }, "compressed", ""});
    c.push_back({"mhd_missing_raw", [](const TempDir& t) {
                     return put(t, "missing.mhd", mhaHead("ElementDataFile = gone.raw\n"));
                 }, "missing", ""});
    c.push_back({"mhd_raw_too_small", [](const TempDir& t) {
                     writeFile(t.file("small.raw"), bytes(10));
                     return put(t, "small.mhd", mhaHead("ElementDataFile = small.raw\n"));
                 }, "holds", ""});
    c.push_back({"mha_negative_spacing", [](const TempDir& t) {
                     return put(t, "negsp.mha", mhaHead("ElementSpacing = 1 -1 1\nElementDataFile = LOCAL\n") + bytes(24));
                 }, "ElementSpacing", ""});
    c.push_back({"mha_unknown_type", [](const TempDir& t) {
                     return put(t, "type.mha", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_STRING\nElementDataFile = LOCAL\n" + bytes(24));
                 }, "ElementType", ""});
    c.push_back({"mha_dimsize_count", [](const TempDir& t) {
                     return put(t, "dims.mha", "NDims = 3\nDimSize = 4 3\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + bytes(24));
                 }, "DimSize", ""});
    c.push_back({"mha_channels", [](const TempDir& t) {
                     return put(t, "rgb.mha", mhaHead("ElementNumberOfChannels = 3\nElementDataFile = LOCAL\n") + bytes(72));
                 }, "Channels", ""});
    c.push_back({"mha_terabytes", [](const TempDir& t) {
                     return put(t, "tera.mha", "NDims = 3\nDimSize = 100000 100000 100000\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n" + bytes(24));
                 }, "", ""});
    c.push_back({"mha_no_data_file", [](const TempDir& t) {
                     return put(t, "nodata.mha", mhaHead(""));
                 }, "ElementDataFile", ""});
    // ---- raw ----
    c.push_back({"raw_size_mismatch", [](const TempDir& t) { return put(t, "vol_4x4x4_uint8.raw", bytes(60)); }, "holds", ""});
    c.push_back({"raw_no_dims_in_name", [](const TempDir& t) { return put(t, "volume.raw", bytes(60)); }, "dimensions", ""});
    c.push_back({"raw_name_claims_terabytes", [](const TempDir& t) {
                     return put(t, "big_99999999x99999999x99999999_float32.raw", bytes(60));
                 }, "", ""});
    // ---- VolVis / Voreen ----
    c.push_back({"volvis_truncated", [](const TempDir& t) {
                     const std::uint16_t d[3] = {100, 100, 100};
                     return put(t, "trunc.dat", std::string(reinterpret_cast<const char*>(d), 6) + bytes(100));
                 }, "holds", ""});
    c.push_back({"volvis_too_short", [](const TempDir& t) { return put(t, "tiny.dat", "ab"); }, "short", ""});
    c.push_back({"volvis_zero_dim", [](const TempDir& t) {
                     const std::uint16_t d[3] = {0, 10, 10};
                     return put(t, "zero.dat", std::string(reinterpret_cast<const char*>(d), 6));
                 }, "dimensions", ""});
    c.push_back({"voreen_dat_missing_raw", [](const TempDir& t) {
                     return put(t, "missing.dat", "ObjectFileName: nope.raw\nResolution: 4 3 2\nFormat: UCHAR\n");
                 }, "missing", ""});
    c.push_back({"voreen_dat_bad_resolution", [](const TempDir& t) {
                     writeFile(t.file("v.raw"), bytes(24));
                     return put(t, "res.dat", "ObjectFileName: v.raw\nResolution: 4 -3 2\nFormat: UCHAR\n");
                 }, "Resolution", ""});
    c.push_back({"voreen_dat_size_mismatch", [](const TempDir& t) {
                     writeFile(t.file("v.raw"), bytes(30));
                     return put(t, "size.dat", "ObjectFileName: v.raw\nResolution: 4 3 2\nFormat: UCHAR\n");
                 }, "holds", ""});
    c.push_back({"voreen_dat_nan_thickness", [](const TempDir& t) {
                     writeFile(t.file("v.raw"), bytes(24));
                     return put(t, "nan.dat", "ObjectFileName: v.raw\nResolution: 4 3 2\nSliceThickness: 1 nan 1\nFormat: UCHAR\n");
                 }, "SliceThickness", ""});
    c.push_back({"vvd_bad_xml", [](const TempDir& t) { return put(t, "bad.vvd", "<VoreenData><Volumes><Volume>"); }, "XML", ""});
    c.push_back({"vvd_no_rawdata", [](const TempDir& t) {
                     return put(t, "noraw.vvd", "<VoreenData><Volumes><Volume></Volume></Volumes></VoreenData>");
                 }, "RawData", ""});
    c.push_back({"vvd_negative_spacing", [](const TempDir& t) {
                     writeFile(t.file("v.raw"), bytes(24));
                     return put(t, "neg.vvd", "<VoreenData><Volumes><Volume><RawData filename=\"v.raw\" format=\"uint8\" x=\"4\" y=\"3\" z=\"2\"/>"
                                              "<MetaData><MetaItem name=\"Spacing\"><value x=\"1\" y=\"-1\" z=\"1\"/></MetaItem></MetaData>"
                                              "</Volume></Volumes></VoreenData>");
                 }, "spacing", ""});
    // ---- DICOM ----
    c.push_back({"dicom_mixed_sizes", [](const TempDir& t) {
                     DicomSliceSpec a, b;
                     b.rows = 4;
                     b.position.z = 1;
                     return dicomFolder(t, "mixedsize", {a, b});
                 }, "mixes slice sizes", ""});
    c.push_back({"dicom_mixed_orientations", [](const TempDir& t) {
                     DicomSliceSpec a, b;
                     b.position.z = 1;
                     const double o[6] = {0, 1, 0, 0, 0, -1};
                     std::copy(o, o + 6, b.orientation);
                     return dicomFolder(t, "mixedori", {a, b});
                 }, "orientations", ""});
    c.push_back({"dicom_duplicate_positions", [](const TempDir& t) {
                     DicomSliceSpec a, b;
                     b.instance = 2;
                     return dicomFolder(t, "dup", {a, b});
                 }, "same position", ""});
    c.push_back({"dicom_negative_pixel_spacing", [](const TempDir& t) {
                     DicomSliceSpec a;
                     a.pixelSpacing = {-0.5, 0.5};
                     return dicomFolder(t, "negsp", {a});
                 }, "spacing", ""});
    c.push_back({"dicom_truncated_pixels", [](const TempDir& t) {
                     const std::string dir = dicomFolder(t, "trunc", {DicomSliceSpec{}});
                     const std::string f = dir + "/s0.dcm";
                     const std::string all = readFile(f);
                     writeFile(f, all.substr(0, all.size() - 40));
                     return dir;
                 }, "", "s0.dcm"});
    c.push_back({"dicom_folder_without_dicom", [](const TempDir& t) {
                     const std::string dir = t.sub("notdicom");
                     writeFile(dir + "/readme.txt", "hello");
                     writeFile(dir + "/x.dcm", "not really DICOM at all");
                     return dir;
                 }, "no DICOM", ""});
    c.push_back({"dicom_garbage_file", [](const TempDir& t) {
                     std::string g(132, 0);
                     std::memcpy(g.data() + 128, "DICM", 4);
                     g += std::string("\x02\x00\x10\x00UI\xff\xff", 8) + bytes(50);
                     return put(t, "garbage.dcm", g);
                 }, "", ""});
    // ---- TIFF ----
    c.push_back({"tiff_truncated", [](const TempDir& t) {
                     const std::string f = t.file("cut.tif");
                     OIIO::ImageSpec spec(64, 64, 1, OIIO::TypeDesc::UINT8);
                     auto out = OIIO::ImageOutput::create("tiff");
                     std::vector<unsigned char> px(64 * 64, 9);
                     out->open(f, spec);
                     out->write_image(OIIO::TypeDesc::UINT8, px.data());
                     out->close();
                     const std::string all = readFile(f);
                     writeFile(f, all.substr(0, 200));
                     return f;
                 }, "", ""});
    c.push_back({"tiff_folder_mixed_sizes", [](const TempDir& t) {
                     const std::string dir = t.sub("tifs");
                     for (int k = 0; k < 2; ++k) {
                         OIIO::ImageSpec spec(8 + k, 8, 1, OIIO::TypeDesc::UINT8);
                         auto out = OIIO::ImageOutput::create("tiff");
                         std::vector<unsigned char> px(static_cast<std::size_t>(9 * 8), 1);
                         out->open(dir + "/" + std::to_string(k) + ".tif", spec);
                         out->write_image(OIIO::TypeDesc::UINT8, px.data());
                         out->close();
                     }
                     return dir;
                 }, "the stack is", ""});
    c.push_back({"tiff_not_tiff", [](const TempDir& t) { return put(t, "fake.tif", "this is not a tiff file at all"); }, "TIFF", ""});
    // ---- generic ----
    c.push_back({"missing_file", [](const TempDir& t) { return t.file("does_not_exist.nrrd"); }, "not found", ""});
    c.push_back({"unknown_format", [](const TempDir& t) { return put(t, "mystery.xyz", "just some text"); }, "unknown volume format", ""});
    return c;
}

struct LimitAddressSpace {
    rlimit old{};
    bool on = false;
    explicit LimitAddressSpace(std::size_t extra) {
        long vmKb = 0;
        std::ifstream f("/proc/self/status");
        std::string line;
        while (std::getline(f, line))
            if (line.rfind("VmSize:", 0) == 0) vmKb = std::stol(line.substr(7));
        if (vmKb <= 0 || getrlimit(RLIMIT_AS, &old) != 0) return;
        rlimit r = old;
        r.rlim_cur = static_cast<rlim_t>(vmKb) * 1024 + extra;
        if (old.rlim_cur != RLIM_INFINITY && old.rlim_cur < r.rlim_cur) return;
        on = setrlimit(RLIMIT_AS, &r) == 0;
    }
    ~LimitAddressSpace() {
        if (on) setrlimit(RLIMIT_AS, &old);
    }
};

class Malformed : public ::testing::TestWithParam<Case> {};

} // namespace

TEST_P(Malformed, GivesInputErrorNamingTheFile) {
    const Case& c = GetParam();
    TempDir t("bad-" + c.name);
    const std::string path = c.make(t);
    const std::string name = c.names.empty() ? fs::path(path).filename().string() : c.names;
    const auto start = std::chrono::steady_clock::now();
    std::string message;
    {
        // Everything here should need a few MiB; 1 GiB more than now catches huge allocations
        // (as std::bad_alloc, which fails the test) without ASan's help.
        LimitAddressSpace limit(std::size_t(1) << 30);
        for (int pass = 0; pass < 2; ++pass) {
            try {
                if (pass == 0) probeVolume(path);
                else loadVolume(path);
                if (pass == 0) continue; // a probe may pass where only the data are bad
                ADD_FAILURE() << c.name << ": no error for " << path;
            } catch (const InputError& e) {
                message = e.what();
                if (pass == 0) {
                    EXPECT_NE(message.find(name), std::string::npos) << "probe message does not name '" << name << "': " << message;
                    // the load must fail as well
                    continue;
                }
            } catch (const std::exception& e) {
                ADD_FAILURE() << c.name << ": " << (pass ? "load" : "probe") << " threw a non-InputError: " << e.what();
            }
        }
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(secs, 10.0) << c.name << " took too long";
    EXPECT_NE(message.find(name), std::string::npos) << "message does not name '" << name << "': " << message;
    if (!c.expect.empty()) {
        EXPECT_NE(message.find(c.expect), std::string::npos) << "message lacks '" << c.expect << "': " << message;
    }
    RecordProperty("message", message);
    std::cout << "  [" << c.name << "] " << message << "\n";
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

TEST(MalformedCorpus, HoldsAtLeastFortyFiles) { EXPECT_GE(corpus().size(), 40u); }
