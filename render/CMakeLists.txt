# render/ is three libraries, each named by what it holds (docs/halo-pipeline.md, "Code layout"):
#   halo_core (core/)  the model: volume, scene, camera, curves, frame setup and plan, the CPU
#                      reference, picking, annotation layout. No GL, no DICOM.
#   halo_io   (io/)    files: the volume and label readers (DCMTK, GDCM, tinyxml2), scene, preset,
#                      sheet and animation files, transfer function files, images and videos.
#   halo_gl   (gl/)    the GL renderer: contexts, pipeline, shaders, and the renders made with it
#                      (tiles, layers, turntables, annotated figures, sheets).
# Each keeps its headers in include/halo, so `#include "halo/Scene.h"` is spelled as before.
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(gl)
# All three, for the programs and tests that use the whole library.
add_library(halo_render INTERFACE)
target_link_libraries(halo_render INTERFACE halo_gl halo_io halo_core)
