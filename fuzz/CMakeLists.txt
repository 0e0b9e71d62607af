# libFuzzer harnesses for the volume parsers that are ours: NRRD, NIfTI, MetaImage,
# Voreen .dat/.vvd, raw/VolVis .dat, and our DICOM series logic on top of DCMTK; and the
# transfer function readers (Slicer, ParaView).
#
# Standalone (what fuzz/run.sh does):  cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
# Inside the project:                  add_subdirectory(fuzz) with -DHALO_BUILD_FUZZERS=ON and clang.
# The harnesses compile their own ASan+UBSan-instrumented copy of the readers.
cmake_minimum_required(VERSION 3.22)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(HaloFuzz C CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(HALO_BUILD_FUZZERS ON CACHE BOOL "" FORCE)
endif()
option(HALO_BUILD_FUZZERS "Build the libFuzzer harnesses (needs clang)" OFF)
if(NOT HALO_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HALO_BUILD_FUZZERS needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
endif()

get_filename_component(HALO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
find_package(glm REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(Threads REQUIRED)
# Debian's OpenImageIO config names /usr/include/opencv4 even without OpenCV installed.
get_target_property(_halo_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_halo_oiio_ok)
foreach(_d IN LISTS _halo_oiio_inc)
  if(EXISTS "${_d}")
    list(APPEND _halo_oiio_ok "${_d}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_halo_oiio_ok}")

set(HALO_IO_SOURCES_ONLY ON)
include(${HALO_ROOT}/render/io/src/io/sources.cmake)

set(HALO_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
add_library(halo_fuzz_core STATIC ${HALO_ROOT}/render/core/src/Volume.cpp ${HALO_ROOT}/render/core/src/Strings.cpp
            ${HALO_IO_SOURCES})
target_include_directories(halo_fuzz_core PUBLIC ${HALO_ROOT}/render/core/include ${HALO_ROOT}/render/io/include
                           PRIVATE ${HALO_ROOT}/render/io/src)
target_include_directories(halo_fuzz_core SYSTEM PRIVATE ${HALO_IO_INCLUDES})
target_link_libraries(halo_fuzz_core PUBLIC glm::glm OpenImageIO::OpenImageIO Threads::Threads ${HALO_IO_LIBRARIES})
target_compile_options(halo_fuzz_core PRIVATE ${HALO_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_options(halo_fuzz_core PUBLIC -fsanitize=address,undefined)

foreach(_f nrrd nifti metaimage voreen raw dicom)
  add_executable(fuzz_${_f} fuzz_${_f}.cpp)
  target_link_libraries(fuzz_${_f} PRIVATE halo_fuzz_core)
  target_compile_options(fuzz_${_f} PRIVATE ${HALO_FUZZ_FLAGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${_f} PRIVATE -fsanitize=fuzzer)
endforeach()
# The transfer function readers (render/io/src/TransferFunctionRead.cpp), on nlohmann/json and tinyxml2.
find_package(nlohmann_json REQUIRED)
add_executable(fuzz_transfer_function fuzz_transfer_function.cpp ${HALO_ROOT}/render/io/src/TransferFunctionRead.cpp
               ${HALO_ROOT}/render/io/src/TextFile.cpp)
target_include_directories(fuzz_transfer_function PRIVATE ${HALO_ROOT}/render/core/include ${HALO_ROOT}/render/io/include)
target_link_libraries(fuzz_transfer_function PRIVATE glm::glm nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
target_compile_options(fuzz_transfer_function PRIVATE ${HALO_FUZZ_FLAGS} -fsanitize=fuzzer)
target_link_options(fuzz_transfer_function PRIVATE -fsanitize=fuzzer,address,undefined)
# fuzz_dicom also loads a DICOM SEG as a label map (the internal io/DicomSegReader.h).
target_include_directories(fuzz_dicom PRIVATE ${HALO_ROOT}/render/io/src)

# Writes small valid files of each format as seed corpora (a DICOM SEG through dcmseg).
add_executable(halo_fuzz_seeds make_seeds.cpp ${HALO_ROOT}/tests/io/TestFiles.cpp ${HALO_ROOT}/tests/io/SegFiles.cpp)
target_include_directories(halo_fuzz_seeds PRIVATE ${HALO_ROOT}/tests/io)
target_link_libraries(halo_fuzz_seeds PRIVATE glm::glm DCMTK::dcmseg DCMTK::dcmfg DCMTK::dcmiod DCMTK::dcmdata ZLIB::ZLIB)
