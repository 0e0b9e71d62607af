# Tests of halo-studio: widget tests on the offscreen platform, and window tests (the main window
# with its GL view, which needs a real GL context) under Xvfb.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)

# A studio test executable: its sources on `lib` (halo_widgets or halo_studio_lib) with Qt's test
# library, moc, and the folder tests write their pictures to.
function(halo_studio_test target lib)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE ${lib} Qt6::Test)
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_compile_definitions(${target} PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
endfunction()

# Settings and autosaves of the tests stay in the build folder.
set(_home "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/data")
function(halo_offscreen_test name target)
  add_test(NAME ${name} COMMAND ${target})
  set_tests_properties(${name} PROPERTIES TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen;${_home}")
endfunction()

halo_studio_test(test_studio_widgets halo_widgets test_widgets.cpp)
# halo_io: the test reads scene files; the widgets themselves link the core only.
target_link_libraries(test_studio_widgets PRIVATE halo_io)
halo_offscreen_test(studio_widgets test_studio_widgets)

halo_studio_test(test_studio_annotations halo_widgets test_annotations_panel.cpp)
halo_offscreen_test(studio_annotations_panel test_studio_annotations)

# The transfer function dock's axis in the scan's units (HU for a CT), offscreen.
halo_studio_test(test_studio_tf_axis halo_widgets test_tf_axis.cpp)
halo_offscreen_test(studio_tf_axis test_studio_tf_axis)
# ...and on the CT head in assumed HU and the trunk phantom, written as MetaImage CTs by scripts/.
target_link_libraries(test_studio_tf_axis PRIVATE halo_io)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(_dir ${CMAKE_BINARY_DIR}/test-data)
  add_custom_command(OUTPUT ${_dir}/trunk-hu.mha COMMAND ${CMAKE_COMMAND} -E make_directory ${_dir}
                     COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/make-body-phantom.py ${_dir}/trunk-hu.mha 128 128 525 --slices 210 420
                     DEPENDS ${PROJECT_SOURCE_DIR}/scripts/make-body-phantom.py ${PROJECT_SOURCE_DIR}/scripts/metaimage_hu.py)
  set(_mha ${_dir}/trunk-hu.mha)
  target_compile_definitions(test_studio_tf_axis PRIVATE HALO_TRUNK_HU_MHA="${_dir}/trunk-hu.mha")
  if(EXISTS "${HALO_SHARED_DATA}/cthead_unc/CThead.1")
    add_custom_command(OUTPUT ${_dir}/cthead-hu.mha COMMAND ${CMAKE_COMMAND} -E make_directory ${_dir}
                       COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/cthead-hu.py ${HALO_SHARED_DATA}/cthead_unc ${_dir}/cthead-hu.mha
                       DEPENDS ${PROJECT_SOURCE_DIR}/scripts/cthead-hu.py ${PROJECT_SOURCE_DIR}/scripts/metaimage_hu.py)
    list(APPEND _mha ${_dir}/cthead-hu.mha)
    target_compile_definitions(test_studio_tf_axis PRIVATE HALO_CTHEAD_HU_MHA="${_dir}/cthead-hu.mha")
  endif()
  add_custom_target(hu_mha_test_volumes DEPENDS ${_mha})
  add_dependencies(test_studio_tf_axis hu_mha_test_volumes)
endif()

# The Open DICOM series browser (app/studio/SeriesDialog), offscreen, on series written with the
# reader tests' helpers (tests/io/TestFiles.cpp, through DCMTK).
find_package(DCMTK CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
halo_studio_test(test_studio_series halo_studio_lib test_series_dialog.cpp ${PROJECT_SOURCE_DIR}/tests/io/TestFiles.cpp)
target_include_directories(test_studio_series PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
target_link_libraries(test_studio_series PRIVATE DCMTK::dcmdata ZLIB::ZLIB)
target_compile_definitions(test_studio_series PRIVATE HALO_SHARED_DATA="${HALO_SHARED_DATA}")
halo_offscreen_test(studio_series_dialog test_studio_series)

# The window tests, run under Xvfb below.
halo_studio_test(test_studio_e2e halo_studio_lib test_e2e.cpp)
target_compile_definitions(test_studio_e2e PRIVATE HALO_RENDER_EXE="$<TARGET_FILE:halo-render>")
add_dependencies(test_studio_e2e halo-render)
# Set orientation… on a scan that stores none (the shared CT head).
halo_studio_test(test_studio_orientation halo_studio_lib test_orientation_studio.cpp)
target_compile_definitions(test_studio_orientation PRIVATE HALO_SHARED_DATA="${HALO_SHARED_DATA}")
# File > Export figure sheet (app/studio/SheetDialog, MainWindowSheet.cpp).
halo_studio_test(test_studio_sheet halo_studio_lib test_sheet_export.cpp)
target_compile_definitions(test_studio_sheet PRIVATE HALO_RENDER_EXE="$<TARGET_FILE:halo-render>")
add_dependencies(test_studio_sheet halo-render)
# What a template needs that the scan lacks, said and offered when applied.
halo_studio_test(test_studio_template_steps halo_studio_lib test_template_steps.cpp)
# File > Import/Export transfer function (MainWindowTransferFunction.cpp).
halo_studio_test(test_studio_transfer_function halo_studio_lib test_transfer_function_studio.cpp)
# The studio under random use (issue 41): seeded random gestures through the real widgets.
halo_studio_test(test_studio_monkey halo_studio_lib test_monkey.cpp MonkeyRun.cpp MonkeyFiles.cpp)
target_compile_definitions(test_studio_monkey PRIVATE HALO_SHARED_DATA="${HALO_SHARED_DATA}")  # the scans it opens
# Nothing lost after a kill (issue 41): the test kills a child window that autosaves, then restores.
halo_studio_test(test_studio_autosave_kill halo_studio_lib test_autosave_kill.cpp)
# "Export is what you see" and the export dialog's print size (issue 34), with the real view.
halo_studio_test(test_studio_export halo_studio_lib test_export.cpp)

find_program(HALO_XVFB_RUN xvfb-run)
if(HALO_XVFB_RUN)
  set(_env "${_home};XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/home/run")
  set(_xvfb ${HALO_XVFB_RUN} -a -s "-screen 0 1280x1024x24")
  function(halo_xvfb_test name target timeout)
    add_test(NAME ${name} COMMAND ${_xvfb} $<TARGET_FILE:${target}>)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} ENVIRONMENT "${_env}")
  endfunction()
  halo_xvfb_test(studio_e2e test_studio_e2e 600)
  halo_xvfb_test(studio_orientation test_studio_orientation 400)
  halo_xvfb_test(studio_sheet_export test_studio_sheet 300)
  halo_xvfb_test(studio_template_steps test_studio_template_steps 300)
  halo_xvfb_test(studio_transfer_function test_studio_transfer_function 300)
  halo_xvfb_test(studio_monkey test_studio_monkey 600)
  halo_xvfb_test(studio_autosave_kill test_studio_autosave_kill 300)
  halo_xvfb_test(studio_export test_studio_export 300)
  # The --screenshot flag: the program starts, draws a full frame, saves the window and quits.
  add_test(NAME studio_screenshot_flag
           COMMAND ${_xvfb} $<TARGET_FILE:halo-studio>
                   --demo-size 48 --window-size 1000x700 --no-restore
                   --screenshot ${CMAKE_BINARY_DIR}/test-output/studio/screenshot-flag.png)
  set_tests_properties(studio_screenshot_flag PROPERTIES TIMEOUT 240 ENVIRONMENT "${_env}")
  # The --export flag writes the figure with the print resolution of --export-dpi (tiffinfo: libtiff-tools).
  set(_flagTif ${CMAKE_CURRENT_BINARY_DIR}/export-flag.tif)  # a folder that exists before any test runs
  add_test(NAME studio_export_flag
           COMMAND sh -c "${HALO_XVFB_RUN} -a -s '-screen 0 1280x1024x24' $<TARGET_FILE:halo-studio> --demo-size 48 --no-restore --export ${_flagTif} --export-size 200x150 --export-dpi 300 && tiffinfo ${_flagTif} | grep -q 'Image Width: 200 Image Length: 150' && tiffinfo ${_flagTif} | grep -q 'Resolution: 300, 300 pixels/inch' && tiffinfo ${_flagTif} | grep -q 'ICC Profile: <present>'")
  set_tests_properties(studio_export_flag PROPERTIES TIMEOUT 240 ENVIRONMENT "${_env}")
  # --export of a scan that stores no orientation warns that the figure may be mirrored; --orient
  # sets it (no warning); a bad code is refused with exit 2, naming --orient. The scan: a 16^3
  # NRRD with only spacings, written here.
  set(_noOrient ${CMAKE_CURRENT_BINARY_DIR}/no-orientation.nrrd)
  set(_studio "${HALO_XVFB_RUN} -a -s '-screen 0 1280x1024x24' $<TARGET_FILE:halo-studio> ${_noOrient} --no-restore --export-size 64x48")
  add_test(NAME studio_export_orient_flag
           COMMAND sh -c "set -e; d=${CMAKE_CURRENT_BINARY_DIR}; printf 'NRRD0004\\ntype: uint8\\ndimension: 3\\nsizes: 16 16 16\\nspacings: 1 1 2\\nencoding: raw\\n\\n' > ${_noOrient}; head -c 4096 /dev/zero >> ${_noOrient}; ${_studio} --export $d/orient-a.png 2> $d/orient-a.err; grep -q 'stores no orientation; .* was assumed and the figure may be mirrored' $d/orient-a.err; ${_studio} --orient lpi --export $d/orient-b.png 2> $d/orient-b.err; ! grep -q 'stores no orientation' $d/orient-b.err; grep -q 'exported' $d/orient-b.err; rc=0; ${_studio} --orient XYZ --export $d/orient-c.png 2> $d/orient-c.err || rc=$?; test $rc -eq 2; grep -q -- \"--orient: 'XYZ' is not an orientation code\" $d/orient-c.err")
  set_tests_properties(studio_export_orient_flag PROPERTIES TIMEOUT 240 ENVIRONMENT "${_env}")
else()
  message(STATUS "xvfb-run not found: the studio end-to-end tests are not registered")
endif()
