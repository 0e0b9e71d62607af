add_executable(halo-render cli/halo_render.cpp)
target_link_libraries(halo-render PRIVATE halo_render)
target_include_directories(halo-render PRIVATE cli)

if(HALO_BUILD_APP AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt)
  add_subdirectory(studio)
endif()
