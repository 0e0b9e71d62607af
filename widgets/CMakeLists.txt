# halo_widgets: the reusable Qt editors and the dock panels that bind them to a SceneModel.
# Added from app/studio/CMakeLists.txt (the top level leaves widgets/ to the application).
find_package(Qt6 REQUIRED COMPONENTS Widgets)

add_library(halo_widgets STATIC
  SceneModel.cpp
  SceneCommand.cpp
  Presets.cpp
  DragField.cpp
  ColorButton.cpp
  RampEditor.cpp
  AngularBrush.cpp
  TransferFunctionPanel.cpp
  HalosPanel.cpp
  ValueInfluencePanel.cpp
  DirectionPanel.cpp
  ProfilePanel.cpp
  FocusPanel.cpp
  DepthFadePanel.cpp
  RenderSettingsPanel.cpp
  ClippingPanel.cpp
  LabelsPanel.cpp
  AnnotationsPanel.cpp
)
set_target_properties(halo_widgets PROPERTIES AUTOMOC ON)
target_include_directories(halo_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(halo_widgets PUBLIC halo_core Qt6::Widgets)
