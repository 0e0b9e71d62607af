# halo-studio: the Qt desktop application. The reusable editors live in widgets/.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets)

if(NOT TARGET halo_widgets)
  add_subdirectory(${PROJECT_SOURCE_DIR}/widgets ${CMAKE_BINARY_DIR}/widgets)
endif()

# Everything but main(), so the tests can drive the main window.
add_library(halo_studio_lib STATIC
  MainWindow.cpp
  MainWindowMenus.cpp
  MainWindowStartup.cpp
  MainWindowLabels.cpp
  MainWindowTemplates.cpp
  HaloView.cpp
  RenderService.cpp
  FocusOverlay.cpp
  DocumentIO.cpp
  ExportDialog.cpp
  ExportFrame.cpp
  MainWindowExport.cpp
  SeriesDialog.cpp
  TurntableDialog.cpp
  MainWindowTurntable.cpp
  MainWindowOrientation.cpp
  OrientationDialog.cpp
  SheetDialog.cpp
  MainWindowSheet.cpp
  MainWindowTransferFunction.cpp
)
set_target_properties(halo_studio_lib PROPERTIES AUTOMOC ON)
# The user guide, for Help > User guide.
qt_add_resources(halo_studio_lib studio_docs PREFIX "/docs" BASE ${PROJECT_SOURCE_DIR}/docs
                 FILES ${PROJECT_SOURCE_DIR}/docs/studio.md)
target_include_directories(halo_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(halo_studio_lib PUBLIC halo_widgets halo_render Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets)

add_executable(halo-studio main.cpp)
target_link_libraries(halo-studio PRIVATE halo_studio_lib)
install(TARGETS halo-studio RUNTIME DESTINATION bin)
