# halo-bench: Table 1, the VTK peer and error against run time. See bench/README.md.
if(DEFINED HALO_SHARED_DATA)
  set(_halo_bench_data "${HALO_SHARED_DATA}")
else()
  get_filename_component(_halo_bench_data "${CMAKE_CURRENT_SOURCE_DIR}/../../shared/data" ABSOLUTE)
endif()

add_executable(halo-bench main.cpp Options.cpp Common.cpp Table1.cpp Scaling.cpp Peer.cpp ErrorGrid.cpp ErrorReport.cpp Plot.cpp Edit.cpp)
target_compile_features(halo-bench PRIVATE cxx_std_20)
# OpenImageIO, nlohmann_json and glm come with halo_core (PUBLIC).
target_link_libraries(halo-bench PRIVATE halo_render)
target_compile_definitions(halo-bench PRIVATE
  HALO_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  HALO_BENCH_SHARED_DATA="${_halo_bench_data}")

# The smoke test: every mode at tiny settings, CSV columns checked (the peer is skipped where
# VTK or Xvfb is missing).
if(HALO_BUILD_TESTS)
  add_test(NAME bench_smoke
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/smoke_test.sh $<TARGET_FILE:halo-bench>
                   ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
