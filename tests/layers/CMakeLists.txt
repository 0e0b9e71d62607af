# render/'s layering, checked (docs/halo-pipeline.md, "Code layout"): the link lines of the core
# and of the widgets hold no GL, OSMesa, EGL, DCMTK or GDCM library, and the core's sources
# include no GL, DICOM or file-format header nor one of io's or gl's. Each check has a control
# that must find what the checked part may not have (io's DICOM, gl's GL), so neither is blind.
include(${PROJECT_SOURCE_DIR}/cmake/LinkClosure.cmake)
set(_links ${CMAKE_CURRENT_BINARY_DIR}/links)
file(MAKE_DIRECTORY ${_links})
# name, target, what the check expects of its link line
set(_checks core halo_core clean widgets halo_widgets clean io halo_io dirty gl halo_gl dirty)
while(_checks)
  list(POP_FRONT _checks name target expect)
  if(NOT TARGET ${target})
    continue()
  endif()
  halo_link_closure(${target} _closure)
  list(JOIN _closure "\n" _text)
  file(WRITE ${_links}/${target}.txt "${_text}\n")
  set(_test layers_link_${name})
  if(expect STREQUAL "dirty")
    set(_test layers_link_control_${name})
  endif()
  add_test(NAME ${_test} COMMAND ${CMAKE_COMMAND} -DLINKS=${_links}/${target}.txt -DEXPECT=${expect}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLinks.cmake)
endwhile()

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME layers_core_includes
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py ${PROJECT_SOURCE_DIR})
  add_test(NAME layers_include_control
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py ${PROJECT_SOURCE_DIR} --control)
endif()
