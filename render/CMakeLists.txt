# halo_core: models, files, CPU reference (no GL). halo_render: the GL renderer and contexts.
add_library(halo_core STATIC
  src/Volume.cpp
  src/DemoVolume.cpp
  src/Curves.cpp
  src/Camera.cpp
  src/Scene.cpp
  src/SceneIO.cpp
  src/SceneMigrations.cpp
  src/Parameters.cpp
  src/SceneIOHalos.cpp
  src/SceneIOLabels.cpp
  src/SceneIOAnnotations.cpp
  src/TextFile.cpp
  src/FrameSetup.cpp
  src/Image.cpp
  src/ColorProfile.cpp
  src/PrintSize.cpp
  src/Annotations.cpp
  src/CpuReference.cpp
  src/CpuHaloField.cpp
  src/Picking.cpp
  src/SceneSetup.cpp
  src/PipelineConstants.cpp
  src/FramePlan.cpp
  src/CutHandles.cpp
  src/LabelMap.cpp
  src/CalloutAnchors.cpp
  src/CalloutLayout.cpp
  src/FigureSvg.cpp
  src/Smoothing.cpp
  src/Animation.cpp
  src/AnimationIO.cpp
  src/FigureSheet.cpp
  src/TransferFunctionIO.cpp
  src/TransferFunctionRead.cpp
)
# Volume readers keep their source list in their own file.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/sources.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/src/io/sources.cmake)
endif()
target_include_directories(halo_core PUBLIC include PRIVATE src)
target_link_libraries(halo_core PUBLIC glm::glm nlohmann_json::nlohmann_json
                      PkgConfig::OIIO Threads::Threads PRIVATE PkgConfig::AV PkgConfig::LCMS2 PkgConfig::TIFF)

add_library(halo_render STATIC
  src/Renderer.cpp
  src/TiledRender.cpp
  src/TurntableRender.cpp
  src/Layers.cpp
  src/AnnotatedRender.cpp
  src/SheetRender.cpp
  src/pipeline/LookupTables.cpp
  src/pipeline/VolumeTextures.cpp
  src/pipeline/FrameTargets.cpp
  src/pipeline/SlabPass.cpp
  src/pipeline/SlabVariant.cpp
  src/pipeline/HaloPasses.cpp
  src/pipeline/TileRuns.cpp
  src/gl/GLObjects.cpp
  src/gl/ShaderLibrary.cpp
  src/context/OSMesaContext.cpp
  src/context/ContextFactory.cpp
)
if(HALO_WITH_EGL)
  target_sources(halo_render PRIVATE src/context/EGLContext.cpp)
  target_compile_definitions(halo_render PRIVATE HALO_WITH_EGL=1)
  target_link_libraries(halo_render PRIVATE PkgConfig::EGL)
endif()
halo_embed_shaders(halo_render)
target_include_directories(halo_render PUBLIC include PRIVATE src)
target_link_libraries(halo_render PUBLIC halo_core PRIVATE halo_glad PkgConfig::OSMESA PkgConfig::TIFF ${CMAKE_DL_LIBS})
halo_embed_files(halo_core embeddedPresets ${PROJECT_SOURCE_DIR}/resources/presets/*.json)
halo_embed_files(halo_core embeddedScenes ${PROJECT_SOURCE_DIR}/resources/scenes/*.json)
