# halo_gl: the GL renderer and the renders made with it (render/CMakeLists.txt).
add_library(halo_gl STATIC
  src/Renderer.cpp
  src/GlBindings.cpp
  src/TiledRender.cpp
  src/TurntableRender.cpp
  src/Layers.cpp
  src/AnnotatedRender.cpp
  src/SheetRender.cpp
  src/WarmPrograms.cpp
  src/pipeline/LookupTables.cpp
  src/pipeline/VolumeTextures.cpp
  src/pipeline/FrameTargets.cpp
  src/pipeline/SlabPass.cpp
  src/pipeline/SlabVariant.cpp
  src/pipeline/HaloPasses.cpp
  src/pipeline/TileRuns.cpp
  src/pipeline/GpuTileLists.cpp
  src/gl/GLObjects.cpp
  src/gl/ShaderLibrary.cpp
  src/context/OSMesaContext.cpp
  src/context/ContextFactory.cpp
)
if(HALO_WITH_EGL)
  target_sources(halo_gl PRIVATE src/context/EGLContext.cpp)
  target_compile_definitions(halo_gl PRIVATE HALO_WITH_EGL=1)
  target_link_libraries(halo_gl PRIVATE PkgConfig::EGL)
endif()
halo_embed_shaders(halo_gl)
target_include_directories(halo_gl PUBLIC include PRIVATE src)
target_link_libraries(halo_gl PUBLIC halo_io halo_core PRIVATE halo_glad PkgConfig::OSMESA ${CMAKE_DL_LIBS})
# Parallel.h, the core's thread helper, is private to the core; the frame targets use it too.
target_include_directories(halo_gl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core/src)
