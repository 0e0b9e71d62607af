# Tests of the volume readers. Linked to halo_io only (with halo_core, which brings OpenImageIO), so
# they build while the GL renderer (halo_render) is in flux.
find_package(GTest REQUIRED)
include(GoogleTest)
find_package(ZLIB REQUIRED)
find_package(DCMTK CONFIG REQUIRED)
if(NOT DEFINED HALO_SHARED_DATA)
  set(HALO_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data")
endif()

add_executable(halo_io_tests
  TestFiles.cpp
  SegFiles.cpp
  test_shared_data.cpp
  test_roundtrip.cpp
  test_malformed.cpp
  test_color_files.cpp
  test_dicom_seg.cpp
  test_thumbnail.cpp
  test_orientation_known.cpp
  test_dicomdir.cpp
)
# dcmseg (with dcmfg, dcmiod) writes the DICOM SEG files of test_dicom_seg.cpp.
target_link_libraries(halo_io_tests PRIVATE halo_io GTest::gtest GTest::gtest_main
                      DCMTK::dcmseg DCMTK::dcmfg DCMTK::dcmiod DCMTK::dcmdata ZLIB::ZLIB PkgConfig::OIIO)
target_compile_definitions(halo_io_tests PRIVATE HALO_SHARED_DATA="${HALO_SHARED_DATA}")
# DCMTK's dcmmkdir (Debian package dcmtk, in .ci/packages-io.txt) writes the patient CD's
# DICOMDIR in RoundTrip.PatientCdWithDicomdir; without it the test says so and uses a stand-in.
find_program(HALO_DCMMKDIR dcmmkdir)
# GDCM's gdcmconv (libgdcm-tools) compresses the test series to JPEG 2000, JPEG-LS and RLE.
find_program(HALO_GDCMCONV gdcmconv)
if(HALO_GDCMCONV)
  target_compile_definitions(halo_io_tests PRIVATE HALO_GDCMCONV="${HALO_GDCMCONV}")
endif()
if(HALO_DCMMKDIR)
  target_compile_definitions(halo_io_tests PRIVATE HALO_DCMMKDIR="${HALO_DCMMKDIR}")
endif()
# DCMTK's dcmcrle RLE-compresses the colour series (gdcmconv's RLE encoder asserts on odd sizes).
find_program(HALO_DCMCRLE dcmcrle)
if(HALO_DCMCRLE)
  target_compile_definitions(halo_io_tests PRIVATE HALO_DCMCRLE="${HALO_DCMCRLE}")
endif()
gtest_discover_tests(halo_io_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# `halo-volume-info FILE [--mem] [--downsample N]`: prints what `halo-render --info` prints and,
# with --mem, the peak memory of the load relative to the voxel bytes.
add_executable(halo-volume-info volume_info_main.cpp)
target_link_libraries(halo-volume-info PRIVATE halo_io)
if(EXISTS "${HALO_SHARED_DATA}/cthead_unc/CThead.nhdr")
  add_test(NAME halo_io_peak_memory_cthead
           COMMAND halo-volume-info "${HALO_SHARED_DATA}/cthead_unc/CThead.nhdr" --mem --max-ratio 1.5)
endif()
