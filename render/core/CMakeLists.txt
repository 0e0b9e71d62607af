# halo_core: the model and the CPU reference (render/CMakeLists.txt says what each library holds).
add_library(halo_core STATIC
  src/Volume.cpp
  src/DemoVolume.cpp
  src/Curves.cpp
  src/Camera.cpp
  src/Scene.cpp
  src/FrameSetup.cpp
  src/PrintSize.cpp
  src/Annotations.cpp
  src/CpuReference.cpp
  src/CpuHaloField.cpp
  src/Picking.cpp
  src/FramePlan.cpp
  src/CutHandles.cpp
  src/LabelMap.cpp
  src/CalloutAnchors.cpp
  src/CalloutLayout.cpp
  src/Smoothing.cpp
)
target_include_directories(halo_core PUBLIC include PRIVATE src)
# OpenImageIO sets the annotations' text (Annotations.cpp).
target_link_libraries(halo_core PUBLIC glm::glm nlohmann_json::nlohmann_json PkgConfig::OIIO Threads::Threads)
# Until the string helpers move (Scene.cpp, LabelMap.cpp include io/IoCommon.h): the io folder
# and library. A cycle of static libraries, which CMake repeats on the link line.
target_include_directories(halo_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../io/src)
target_link_libraries(halo_core PRIVATE halo_io)
