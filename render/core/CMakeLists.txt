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
  src/Parameters.cpp
  src/Strings.cpp
  src/ImageOps.cpp
  src/QualityPresets.cpp
)
target_include_directories(halo_core PUBLIC include PRIVATE src)
# OpenImageIO sets the annotations' text (Annotations.cpp).
target_link_libraries(halo_core PUBLIC glm::glm PkgConfig::OIIO Threads::Threads)
