# halo_io: files (render/CMakeLists.txt says what each library holds).
add_library(halo_io STATIC
  src/SceneIO.cpp
  src/SceneMigrations.cpp
  src/SceneIOHalos.cpp
  src/SceneIOLabels.cpp
  src/SceneIOAnnotations.cpp
  src/TextFile.cpp
  src/Image.cpp
  src/LayeredImage.cpp
  src/ColorProfile.cpp
  src/SceneSetup.cpp
  src/FigureSvg.cpp
  src/Animation.cpp
  src/AnimationIO.cpp
  src/FigureSheet.cpp
  src/TransferFunctionIO.cpp
  src/TransferFunctionRead.cpp
)
# Volume readers keep their source list in their own file.
include(${CMAKE_CURRENT_SOURCE_DIR}/src/io/sources.cmake)
target_include_directories(halo_io PUBLIC include PRIVATE src)
target_link_libraries(halo_io PUBLIC halo_core nlohmann_json::nlohmann_json PRIVATE PkgConfig::AV PkgConfig::LCMS2 PkgConfig::TIFF)
halo_embed_files(halo_io embeddedPresets ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
halo_embed_files(halo_io embeddedScenes ${PROJECT_SOURCE_DIR}/resources/scenes/*.json)
