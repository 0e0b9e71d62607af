# Volume readers. Included from render/io/CMakeLists.txt after halo_io is defined.
# Uses CMAKE_CURRENT_LIST_DIR so it also works when included from fuzz/CMakeLists.txt.
find_package(ZLIB REQUIRED)
find_package(DCMTK CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
# GDCM (libgdcm-dev, with OpenJPEG and CharLS) decodes what DCMTK's free codecs cannot: JPEG 2000.
find_package(GDCM CONFIG REQUIRED)

set(HALO_IO_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/TextParsing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Files.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Samples.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RawSpec.cpp
  ${CMAKE_CURRENT_LIST_DIR}/PieceReader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/VolumeBuilder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TextHeader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/NrrdReader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/NiftiReader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/MetaImageReader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RawReaders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DicomReader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DicomPlan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DicomDir.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DicomPixels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DicomThumbnail.cpp
  ${CMAKE_CURRENT_LIST_DIR}/TiffReader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/VolumeIO.cpp
  ${CMAKE_CURRENT_LIST_DIR}/LabelReader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/DicomSegReader.cpp
)
# DICOM SEG label maps (DicomSegReader.cpp) through DCMTK's dcmseg, on dcmfg and dcmiod.
set(HALO_IO_LIBRARIES ZLIB::ZLIB DCMTK::dcmseg DCMTK::dcmfg DCMTK::dcmiod DCMTK::dcmdata DCMTK::dcmjpeg DCMTK::dcmjpls
    DCMTK::oflog DCMTK::ofstd
    tinyxml2::tinyxml2 gdcmMSFF)
set(HALO_IO_INCLUDES ${GDCM_INCLUDE_DIRS})

if(TARGET halo_io AND NOT HALO_IO_SOURCES_ONLY)
  target_sources(halo_io PRIVATE ${HALO_IO_SOURCES})
  target_include_directories(halo_io PRIVATE ${CMAKE_CURRENT_LIST_DIR}/..)
  target_include_directories(halo_io SYSTEM PRIVATE ${HALO_IO_INCLUDES})
  target_link_libraries(halo_io PRIVATE ${HALO_IO_LIBRARIES})
endif()
