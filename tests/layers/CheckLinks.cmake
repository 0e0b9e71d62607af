# cmake -DLINKS=<file> -DEXPECT=clean|dirty -P CheckLinks.cmake
# LINKS holds one library a line (halo_link_closure, tests/layers/CMakeLists.txt). "clean": fails
# naming every GL, OSMesa, EGL, DCMTK or GDCM library, or our io/gl library, on the line.
# "dirty": the control; fails when none is found (the walk would then see nothing).
file(STRINGS "${LINKS}" libs)
set(bad)
foreach(lib IN LISTS libs)
  string(TOLOWER "${lib}" l)
  if(l MATCHES "^halo_(gl|io|glad)$" OR l MATCHES "osmesa" OR l MATCHES "(^|[/:])(lib)?egl"
     OR l MATCHES "opengl" OR l MATCHES "(^|[/:])libgl([.x]|$)" OR l MATCHES "glad"
     OR l MATCHES "dcmtk" OR l MATCHES "(^|[/:])(lib)?dcm" OR l MATCHES "gdcm")
    list(APPEND bad "${lib}")
  endif()
endforeach()
list(LENGTH libs n)
if(EXPECT STREQUAL "clean" AND bad)
  list(JOIN bad "\n  " shown)
  message(FATAL_ERROR "${LINKS}: the link line holds GL or DICOM libraries:\n  ${shown}")
elseif(EXPECT STREQUAL "dirty" AND NOT bad)
  message(FATAL_ERROR "${LINKS}: no GL or DICOM library among ${n} found; the walk is blind")
endif()
list(LENGTH bad nb)
message(STATUS "${LINKS}: ${n} libraries, ${nb} GL or DICOM (${EXPECT} expected)")
