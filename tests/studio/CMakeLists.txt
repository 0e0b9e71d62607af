# Tests of halo-studio: widget tests on the offscreen platform, and an end-to-end test
# of the main window under Xvfb (the view needs a real GL context).
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)

add_executable(test_studio_widgets test_widgets.cpp)
# halo_io: the test reads scene files; the widgets themselves link the core only.
target_link_libraries(test_studio_widgets PRIVATE halo_widgets halo_io Qt6::Test)
set_target_properties(test_studio_widgets PROPERTIES AUTOMOC ON)
add_test(NAME studio_widgets COMMAND test_studio_widgets)
set_tests_properties(studio_widgets PROPERTIES TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/data")

add_executable(test_studio_annotations test_annotations_panel.cpp)
target_link_libraries(test_studio_annotations PRIVATE halo_widgets Qt6::Test)
set_target_properties(test_studio_annotations PROPERTIES AUTOMOC ON)
add_test(NAME studio_annotations_panel COMMAND test_studio_annotations)
set_tests_properties(studio_annotations_panel PROPERTIES TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/data")

# The transfer function dock's axis in the scan's units (HU for a CT), offscreen.
add_executable(test_studio_tf_axis test_tf_axis.cpp)
target_link_libraries(test_studio_tf_axis PRIVATE halo_widgets Qt6::Test)
set_target_properties(test_studio_tf_axis PROPERTIES AUTOMOC ON)
target_compile_definitions(test_studio_tf_axis PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
add_test(NAME studio_tf_axis COMMAND test_studio_tf_axis)
set_tests_properties(studio_tf_axis PROPERTIES TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/data")

# The Open DICOM series browser (app/studio/SeriesDialog), offscreen, on series written with the
# reader tests' helpers (tests/io/TestFiles.cpp, through DCMTK).
find_package(DCMTK CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
add_executable(test_studio_series test_series_dialog.cpp ${PROJECT_SOURCE_DIR}/tests/io/TestFiles.cpp)
target_include_directories(test_studio_series PRIVATE ${PROJECT_SOURCE_DIR}/tests/io)
target_link_libraries(test_studio_series PRIVATE halo_studio_lib Qt6::Test DCMTK::dcmdata ZLIB::ZLIB)
set_target_properties(test_studio_series PROPERTIES AUTOMOC ON)
target_compile_definitions(test_studio_series PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
                           HALO_SHARED_DATA="${HALO_SHARED_DATA}")
add_test(NAME studio_series_dialog COMMAND test_studio_series)
set_tests_properties(studio_series_dialog PROPERTIES TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/data")

add_executable(test_studio_e2e test_e2e.cpp)
target_link_libraries(test_studio_e2e PRIVATE halo_studio_lib Qt6::Test)
set_target_properties(test_studio_e2e PROPERTIES AUTOMOC ON)
target_compile_definitions(test_studio_e2e PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
                           HALO_RENDER_EXE="$<TARGET_FILE:halo-render>")
add_dependencies(test_studio_e2e halo-render)

# Set orientation… on a scan that stores none (the shared CT head), under Xvfb like the e2e test.
add_executable(test_studio_orientation test_orientation_studio.cpp)
target_link_libraries(test_studio_orientation PRIVATE halo_studio_lib Qt6::Test)
set_target_properties(test_studio_orientation PROPERTIES AUTOMOC ON)
target_compile_definitions(test_studio_orientation PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
                           HALO_SHARED_DATA="${HALO_SHARED_DATA}")
# File > Export figure sheet (app/studio/SheetDialog, MainWindowSheet.cpp), under Xvfb below.
add_executable(test_studio_sheet test_sheet_export.cpp)
target_link_libraries(test_studio_sheet PRIVATE halo_studio_lib Qt6::Test)
set_target_properties(test_studio_sheet PROPERTIES AUTOMOC ON)
target_compile_definitions(test_studio_sheet PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
                           HALO_RENDER_EXE="$<TARGET_FILE:halo-render>")
add_dependencies(test_studio_sheet halo-render)

# What a template needs that the scan lacks, said and offered when applied, under Xvfb below.
add_executable(test_studio_template_steps test_template_steps.cpp)
target_link_libraries(test_studio_template_steps PRIVATE halo_studio_lib Qt6::Test)
set_target_properties(test_studio_template_steps PROPERTIES AUTOMOC ON)
target_compile_definitions(test_studio_template_steps PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
# File > Import/Export transfer function (MainWindowTransferFunction.cpp), under Xvfb below.
add_executable(test_studio_transfer_function test_transfer_function_studio.cpp)
target_link_libraries(test_studio_transfer_function PRIVATE halo_studio_lib Qt6::Test)
set_target_properties(test_studio_transfer_function PROPERTIES AUTOMOC ON)
target_compile_definitions(test_studio_transfer_function PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")

# The studio under random use (issue 41): seeded random gestures through the real widgets.
add_executable(test_studio_monkey test_monkey.cpp MonkeyRun.cpp)
target_link_libraries(test_studio_monkey PRIVATE halo_studio_lib Qt6::Test)
set_target_properties(test_studio_monkey PROPERTIES AUTOMOC ON)
target_compile_definitions(test_studio_monkey PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")

# Nothing lost after a kill (issue 41): the test kills a child window that autosaves, then restores.
add_executable(test_studio_autosave_kill test_autosave_kill.cpp)
target_link_libraries(test_studio_autosave_kill PRIVATE halo_studio_lib Qt6::Test)
set_target_properties(test_studio_autosave_kill PROPERTIES AUTOMOC ON)
target_compile_definitions(test_studio_autosave_kill PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")

find_program(HALO_XVFB_RUN xvfb-run)
if(HALO_XVFB_RUN)
  set(_env "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/config;XDG_DATA_HOME=${CMAKE_CURRENT_BINARY_DIR}/home/data;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/home/run")
  add_test(NAME studio_e2e
           COMMAND ${HALO_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_studio_e2e>)
  set_tests_properties(studio_e2e PROPERTIES TIMEOUT 600 ENVIRONMENT "${_env}")
  add_test(NAME studio_orientation
           COMMAND ${HALO_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_studio_orientation>)
  set_tests_properties(studio_orientation PROPERTIES TIMEOUT 400 ENVIRONMENT "${_env}")
  add_test(NAME studio_sheet_export
           COMMAND ${HALO_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_studio_sheet>)
  set_tests_properties(studio_sheet_export PROPERTIES TIMEOUT 300 ENVIRONMENT "${_env}")
  add_test(NAME studio_template_steps
           COMMAND ${HALO_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_studio_template_steps>)
  set_tests_properties(studio_template_steps PROPERTIES TIMEOUT 300 ENVIRONMENT "${_env}")
  add_test(NAME studio_transfer_function
           COMMAND ${HALO_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_studio_transfer_function>)
  set_tests_properties(studio_transfer_function PROPERTIES TIMEOUT 300 ENVIRONMENT "${_env}")
  add_test(NAME studio_monkey
           COMMAND ${HALO_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_studio_monkey>)
  set_tests_properties(studio_monkey PROPERTIES TIMEOUT 600 ENVIRONMENT "${_env}")
  add_test(NAME studio_autosave_kill
           COMMAND ${HALO_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_studio_autosave_kill>)
  set_tests_properties(studio_autosave_kill PROPERTIES TIMEOUT 300 ENVIRONMENT "${_env}")
  # The --screenshot flag: the program starts, draws a full frame, saves the window and quits.
  add_test(NAME studio_screenshot_flag
           COMMAND ${HALO_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:halo-studio>
                   --demo-size 48 --window-size 1000x700 --no-restore
                   --screenshot ${CMAKE_BINARY_DIR}/test-output/studio/screenshot-flag.png)
  set_tests_properties(studio_screenshot_flag PROPERTIES TIMEOUT 240 ENVIRONMENT "${_env}")
  # The --export flag writes the figure with the print resolution of --export-dpi (tiffinfo: libtiff-tools).
  set(_flagTif ${CMAKE_CURRENT_BINARY_DIR}/export-flag.tif)  # a folder that exists before any test runs
  add_test(NAME studio_export_flag
           COMMAND sh -c "${HALO_XVFB_RUN} -a -s '-screen 0 1280x1024x24' $<TARGET_FILE:halo-studio> --demo-size 48 --no-restore --export ${_flagTif} --export-size 200x150 --export-dpi 300 && tiffinfo ${_flagTif} | grep -q 'Image Width: 200 Image Length: 150' && tiffinfo ${_flagTif} | grep -q 'Resolution: 300, 300 pixels/inch' && tiffinfo ${_flagTif} | grep -q 'ICC Profile: <present>'")
  set_tests_properties(studio_export_flag PROPERTIES TIMEOUT 240 ENVIRONMENT "${_env}")
else()
  message(STATUS "xvfb-run not found: the studio end-to-end tests are not registered")
endif()

# "Export is what you see" and the export dialog's print size (issue 34), with the real view.
add_executable(test_studio_export test_export.cpp)
target_link_libraries(test_studio_export PRIVATE halo_studio_lib Qt6::Test)
set_target_properties(test_studio_export PROPERTIES AUTOMOC ON)
target_compile_definitions(test_studio_export PRIVATE HALO_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output")
if(HALO_XVFB_RUN)
  add_test(NAME studio_export
           COMMAND ${HALO_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_studio_export>)
  set_tests_properties(studio_export PROPERTIES TIMEOUT 300 ENVIRONMENT "${_env}")
endif()
