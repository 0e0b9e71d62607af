cmake_minimum_required(VERSION 3.22)
project(HaloStudio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HALO_BUILD_TESTS "Build the tests" ON)
option(HALO_BUILD_APP "Build the Qt application halo-studio" ON)
option(HALO_WITH_EGL "Build the EGL (headless GPU) context" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)
# OpenImageIO through pkg-config: Debian's CMake config names /usr/include/opencv4, which
# need not exist.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# libtiff for layered TIFFs with named pages (OpenImageIO 2.4 writes no PageName).
pkg_check_modules(TIFF REQUIRED IMPORTED_TARGET libtiff-4)
# Colour profiles of exported figures (sRGB made by LittleCMS, CMYK separation): liblcms2-dev.
pkg_check_modules(LCMS2 REQUIRED IMPORTED_TARGET lcms2)
# Turntable videos (MP4, H.264): the FFmpeg libraries (libavcodec-dev, libavformat-dev, libswscale-dev).
pkg_check_modules(AV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
if(HALO_WITH_EGL)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  if(NOT EGL_FOUND)
    message(STATUS "EGL not found: building without the EGL context")
    set(HALO_WITH_EGL OFF)
  endif()
endif()

include(GladLoader)
include(EmbedShaders)

add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)

if(HALO_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(render)
add_subdirectory(app)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
# libFuzzer harnesses of our own parsers; HALO_BUILD_FUZZERS (default OFF, needs clang) inside.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(HALO_BUILD_TESTS)
  add_subdirectory(tests)
endif()
