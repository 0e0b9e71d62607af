find_package(GTest REQUIRED)
include(GoogleTest)
set(HALO_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Real scans for tests")

function(halo_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE halo_render GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HALO_SHARED_DATA="${HALO_SHARED_DATA}"
                             HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # HALO_CHECK_UNIFORMS: a uniform set by a name its program lacks fails (pipeline/Uniforms.h).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT HALO_CHECK_UNIFORMS=1)
endfunction()

# Tests of the volume readers live in tests/io.
option(HALO_IO_TESTS "Build the volume reader tests" ON)
if(HALO_IO_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/io/CMakeLists.txt)
  add_subdirectory(io)
endif()

add_library(halo_testutil STATIC TestUtil.cpp)
target_link_libraries(halo_testutil PUBLIC halo_render GTest::gtest)
target_compile_definitions(halo_testutil PUBLIC HALO_SHARED_DATA="${HALO_SHARED_DATA}"
                           HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
target_include_directories(halo_testutil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

function(halo_gl_test name)
  halo_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE halo_testutil)
endfunction()

halo_gl_test(test_gl_vs_cpu test_gl_vs_cpu.cpp)
halo_gl_test(test_reconstruction test_reconstruction.cpp)
# The shaders as programs; reaches into the GL pipeline (ShaderLibrary, SlabVariant).
halo_gl_test(test_shaders test_shaders.cpp)
target_include_directories(test_shaders PRIVATE ${PROJECT_SOURCE_DIR}/render/gl/src)
target_link_libraries(test_shaders PRIVATE halo_glad)
halo_gl_test(test_partition test_partition.cpp)

# Tests of the Qt application live in tests/studio.
if(HALO_BUILD_APP AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt)
  add_subdirectory(studio)
endif()
# render/'s layering: what the core and the widgets link and include (tests/layers).
add_subdirectory(layers)

halo_test(test_scene_io test_scene_io.cpp)
# Imported transfer functions through templates (issue 40).
halo_test(test_tf_templates test_tf_templates.cpp)
halo_test(test_scene_versions test_scene_versions.cpp test_scene_migrations.cpp test_parameters.cpp)
target_compile_definitions(test_scene_versions PRIVATE HALO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
halo_test(test_cli test_cli.cpp)
halo_test(test_orientation_from_views test_orientation_from_views.cpp)
target_compile_definitions(test_cli PRIVATE HALO_RENDER_EXE="$<TARGET_FILE:halo-render>")
add_dependencies(test_cli halo-render)
halo_gl_test(test_halos test_halos.cpp)
halo_gl_test(test_invariance test_invariance.cpp)
halo_gl_test(test_smoothing test_smoothing.cpp)
halo_gl_test(test_depth_fade test_depth_fade.cpp)
halo_gl_test(test_animation test_animation.cpp)
halo_gl_test(test_stiff test_stiff.cpp)
halo_gl_test(test_framing test_framing.cpp)
halo_gl_test(test_annotations test_annotations.cpp)
halo_gl_test(test_orientation test_orientation.cpp)
halo_test(test_image_metrics test_image_metrics.cpp)
halo_gl_test(test_clipping test_clipping.cpp)
halo_gl_test(test_callouts test_callouts.cpp)
target_compile_definitions(test_callouts PRIVATE HALO_RENDER_EXE="$<TARGET_FILE:halo-render>")
add_dependencies(test_callouts halo-render)
halo_gl_test(test_resolution test_resolution.cpp)
halo_gl_test(test_halo_lines test_halo_lines.cpp)
halo_gl_test(test_tiles test_tiles.cpp)
halo_gl_test(test_termination test_termination.cpp)
halo_gl_test(test_tile_lists test_tile_lists.cpp)
halo_gl_test(test_passes test_passes.cpp)
halo_gl_test(test_empty_space test_empty_space.cpp)
halo_gl_test(test_surface_subsamples test_surface_subsamples.cpp)
# Draft and Final (halo/QualityPresets.h) on the CT head, as halo-bench error recommended them.
halo_gl_test(test_quality_presets test_quality_presets.cpp)
halo_gl_test(test_labels test_labels.cpp)
halo_gl_test(test_color_volumes test_color_volumes.cpp)
halo_test(test_pipeline test_pipeline.cpp)
# Print size and colour profiles: the files read with libtiff, zlib (PNG chunks) and LittleCMS.
find_package(ZLIB REQUIRED)
halo_gl_test(test_print test_print.cpp)
target_link_libraries(test_print PRIVATE PkgConfig::LCMS2 PkgConfig::TIFF ZLIB::ZLIB)
halo_gl_test(test_sheet test_sheet.cpp)
halo_gl_test(test_template_promises test_template_promises.cpp)
halo_test(test_sheet_cli test_sheet_cli.cpp)
target_compile_definitions(test_sheet_cli PRIVATE HALO_RENDER_EXE="$<TARGET_FILE:halo-render>")
add_dependencies(test_sheet_cli halo-render)

# The lengths report (scripts/code-lengths.py, universal-ctags): fails only on a function over
# 250 lines or a file over 1000 outside tests/; its own fixture checks a head over three lines.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(_lengths ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/code-lengths.py)
  add_test(NAME code_layout_limits COMMAND ${_lengths} ${PROJECT_SOURCE_DIR})
  add_test(NAME code_lengths_report COMMAND ${_lengths} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/code-lengths)
  set_tests_properties(code_lengths_report PROPERTIES PASS_REGULAR_EXPRESSION " 8  render/heads.cpp:3  headOverLines")
  add_test(NAME code_lengths_gate COMMAND ${_lengths} ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/code-lengths --fail-function 7)
  set_tests_properties(code_lengths_gate PROPERTIES PASS_REGULAR_EXPRESSION "heads.cpp:3 headOverLines is 8 lines, over the 7-line")
endif()
halo_gl_test(test_transfer_functions test_transfer_functions.cpp)
target_compile_definitions(test_transfer_functions PRIVATE HALO_RENDER_EXE="$<TARGET_FILE:halo-render>")
add_dependencies(test_transfer_functions halo-render)
# Slicer's CT presets on CTs in HU (issue 40): the body phantom's trunk and the CT head with its
# assumed offset, written as NIfTI with a rescale by scripts/ at build time (skipped without Python).
halo_gl_test(test_hu_phantom test_hu_phantom.cpp)
if(Python3_Interpreter_FOUND)
  set(_trunk ${CMAKE_BINARY_DIR}/test-data/trunk-hu.nii)
  add_custom_command(OUTPUT ${_trunk} COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/test-data
                     COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/make-body-phantom.py ${_trunk} 128 128 525 --slices 210 420
                     DEPENDS ${PROJECT_SOURCE_DIR}/scripts/make-body-phantom.py ${PROJECT_SOURCE_DIR}/scripts/nifti_hu.py)
  set(_hu_files ${_trunk})
  target_compile_definitions(test_hu_phantom PRIVATE HALO_TRUNK_HU="${_trunk}")
  if(EXISTS "${HALO_SHARED_DATA}/cthead_unc/CThead.1")
    set(_cthead ${CMAKE_BINARY_DIR}/test-data/cthead-hu.nii)
    add_custom_command(OUTPUT ${_cthead} COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/test-data
                       COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/cthead-hu.py ${HALO_SHARED_DATA}/cthead_unc ${_cthead}
                       DEPENDS ${PROJECT_SOURCE_DIR}/scripts/cthead-hu.py ${PROJECT_SOURCE_DIR}/scripts/nifti_hu.py)
    list(APPEND _hu_files ${_cthead})
    target_compile_definitions(test_hu_phantom PRIVATE HALO_CTHEAD_HU="${_cthead}")
  endif()
  add_custom_target(hu_test_volumes DEPENDS ${_hu_files})
  add_dependencies(test_hu_phantom hu_test_volumes)
endif()
# Stored reference images (tests/baselines, scripts/make-baselines.sh) against GL and the CPU reference.
halo_gl_test(test_baselines test_baselines.cpp)
target_compile_definitions(test_baselines PRIVATE HALO_BASELINES="${CMAKE_CURRENT_SOURCE_DIR}/baselines")
