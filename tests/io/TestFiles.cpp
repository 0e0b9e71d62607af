#include "TestFiles.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>
#include <zlib.h>

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace halo::test {

TempDir::TempDir(const std::string& name) {
    static std::mt19937_64 rng(std::random_device{}());
    path_ = fs::temp_directory_path() /
            ("halo-io-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(rng() % 1000000));
    fs::remove_all(path_);
    fs::create_directories(path_);
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

std::string TempDir::sub(const std::string& name) const {
    fs::create_directories(path_ / name);
    return (path_ / name).string();
}

void writeFile(const std::string& path, const std::string& bytes) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f) throw std::runtime_error("cannot write " + path);
}

std::string readFile(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

static std::string deflateWith(const std::string& raw, int windowBits) {
    z_stream zs{};
    if (deflateInit2(&zs, 6, Z_DEFLATED, windowBits, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw std::runtime_error("zlib");
    std::string out(deflateBound(&zs, raw.size()) + 64, '\0');
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
    zs.avail_in = static_cast<uInt>(raw.size());
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = static_cast<uInt>(out.size());
    if (deflate(&zs, Z_FINISH) != Z_STREAM_END) throw std::runtime_error("deflate");
    out.resize(zs.total_out);
    deflateEnd(&zs);
    return out;
}

std::string gzipBytes(const std::string& raw) { return deflateWith(raw, 15 + 16); }
std::string zlibBytes(const std::string& raw) { return deflateWith(raw, 15); }

namespace {
template <class T> void put(std::string& h, std::size_t off, T v) { std::memcpy(h.data() + off, &v, sizeof(T)); }
} // namespace

std::string niftiHeader(const NiftiSpec& s) {
    if (s.version == 1) {
        std::string h(352, '\0');
        put<std::int32_t>(h, 0, 348);
        const std::int16_t dim[8] = {3, static_cast<std::int16_t>(s.dims.x), static_cast<std::int16_t>(s.dims.y),
                                     static_cast<std::int16_t>(s.dims.z), 1, 1, 1, 1};
        for (int i = 0; i < 8; ++i) put<std::int16_t>(h, 40 + 2 * i, dim[i]);
        put<std::int16_t>(h, 70, static_cast<std::int16_t>(s.datatype));
        put<std::int16_t>(h, 72, static_cast<std::int16_t>(s.bitpix));
        const float pd[8] = {static_cast<float>(s.qfac), static_cast<float>(s.pixdim.x), static_cast<float>(s.pixdim.y),
                             static_cast<float>(s.pixdim.z), 1, 0, 0, 0};
        for (int i = 0; i < 8; ++i) put<float>(h, 76 + 4 * i, pd[i]);
        put<float>(h, 108, static_cast<float>(s.voxOffset < 0 ? 352 : s.voxOffset));
        put<float>(h, 112, static_cast<float>(s.slope));
        put<float>(h, 116, static_cast<float>(s.inter));
        h[123] = static_cast<char>(s.units);
        put<std::int16_t>(h, 252, static_cast<std::int16_t>(s.qformCode));
        put<std::int16_t>(h, 254, static_cast<std::int16_t>(s.sformCode));
        for (int i = 0; i < 3; ++i) put<float>(h, 256 + 4 * i, static_cast<float>(s.quat[i]));
        for (int i = 0; i < 3; ++i) put<float>(h, 268 + 4 * i, static_cast<float>(s.qoffset[i]));
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) put<float>(h, 280 + 16 * r + 4 * c, static_cast<float>(s.srow[r][c]));
        std::memcpy(h.data() + 344, "n+1\0", 4);
        return h;
    }
    std::string h(544, '\0');
    put<std::int32_t>(h, 0, 540);
    std::memcpy(h.data() + 4, "n+2\0\r\n\032\n", 8);
    put<std::int16_t>(h, 12, static_cast<std::int16_t>(s.datatype));
    put<std::int16_t>(h, 14, static_cast<std::int16_t>(s.bitpix));
    const std::int64_t dim[8] = {3, s.dims.x, s.dims.y, s.dims.z, 1, 1, 1, 1};
    for (int i = 0; i < 8; ++i) put<std::int64_t>(h, 16 + 8 * i, dim[i]);
    const double pd[8] = {s.qfac, s.pixdim.x, s.pixdim.y, s.pixdim.z, 1, 0, 0, 0};
    for (int i = 0; i < 8; ++i) put<double>(h, 104 + 8 * i, pd[i]);
    put<std::int64_t>(h, 168, s.voxOffset < 0 ? 544 : s.voxOffset);
    put<double>(h, 176, s.slope);
    put<double>(h, 184, s.inter);
    put<std::int32_t>(h, 344, s.qformCode);
    put<std::int32_t>(h, 348, s.sformCode);
    for (int i = 0; i < 3; ++i) put<double>(h, 352 + 8 * i, s.quat[i]);
    for (int i = 0; i < 3; ++i) put<double>(h, 376 + 8 * i, s.qoffset[i]);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) put<double>(h, 400 + 32 * r + 8 * c, s.srow[r][c]);
    put<std::int32_t>(h, 500, s.units);
    return h;
}

void writeDicomSlice(const std::string& path, const DicomSliceSpec& s, const std::vector<std::uint16_t>& pixels) {
    DcmFileFormat ff;
    DcmDataset* d = ff.getDataset();
    auto str = [&](const DcmTagKey& k, const std::string& v) {
        if (d->putAndInsertString(k, v.c_str()).bad()) throw std::runtime_error("dicom put");
    };
    auto num = [](double v) {
        std::ostringstream o;
        o.precision(10);
        o << v;
        return o.str();
    };
    str(DCM_SOPClassUID, UID_CTImageStorage);
    str(DCM_SOPInstanceUID, s.seriesUid + "." + std::to_string(s.instance));
    str(DCM_StudyInstanceUID, "1.2.3");
    str(DCM_SeriesInstanceUID, s.seriesUid);
    str(DCM_Modality, s.modality);
    str(DCM_SeriesDescription, s.description);
    str(DCM_PatientName, s.patient);
    str(DCM_PatientID, "HALO0001");
    str(DCM_StudyDate, "20261215");
    str(DCM_StudyTime, "120000");
    str(DCM_StudyID, "1");
    str(DCM_StudyDescription, "halo test study");
    str(DCM_SeriesNumber, std::to_string(s.seriesNumber));
    str(DCM_InstanceNumber, std::to_string(s.instance));
    if (s.writePosition) {
        str(DCM_ImagePositionPatient, num(s.position.x) + "\\" + num(s.position.y) + "\\" + num(s.position.z));
        std::string o;
        for (int i = 0; i < 6; ++i) {
            if (i) o += '\\';
            o += num(s.orientation[i]);
        }
        str(DCM_ImageOrientationPatient, o);
    }
    str(DCM_PixelSpacing, num(s.pixelSpacing.x) + "\\" + num(s.pixelSpacing.y));
    str(DCM_SliceThickness, "2");
    str(DCM_RescaleSlope, s.slope);
    str(DCM_RescaleIntercept, s.intercept);
    str(DCM_PhotometricInterpretation, "MONOCHROME2");
    d->putAndInsertUint16(DCM_SamplesPerPixel, 1);
    d->putAndInsertUint16(DCM_Rows, static_cast<Uint16>(s.rows));
    d->putAndInsertUint16(DCM_Columns, static_cast<Uint16>(s.cols));
    d->putAndInsertUint16(DCM_BitsAllocated, 16);
    d->putAndInsertUint16(DCM_BitsStored, static_cast<Uint16>(s.bitsStored));
    d->putAndInsertUint16(DCM_HighBit, static_cast<Uint16>(s.bitsStored - 1));
    d->putAndInsertUint16(DCM_PixelRepresentation, s.signedPixels ? 1 : 0);
    d->putAndInsertUint16Array(DCM_PixelData, pixels.data(), static_cast<unsigned long>(pixels.size()));
    const OFCondition c = ff.saveFile(path.c_str(), EXS_LittleEndianExplicit);
    if (c.bad()) throw std::runtime_error(std::string("dicom save: ") + c.text());
}

} // namespace halo::test
