# Generates the OpenGL 4.5 core loader at build time with Debian's python3-glad (offline with
# --reproducible). The loader takes a getProcAddress, so one renderer runs under OSMesa, EGL and Qt.
find_program(HALO_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT HALO_SYSTEM_PYTHON)
  find_program(HALO_SYSTEM_PYTHON NAMES python3 REQUIRED)
endif()
execute_process(COMMAND ${HALO_SYSTEM_PYTHON} -c "import glad" RESULT_VARIABLE _glad_rc
                OUTPUT_QUIET ERROR_QUIET)
if(NOT _glad_rc EQUAL 0)
  message(FATAL_ERROR "python3-glad is required (apt-get install python3-glad); "
                      "${HALO_SYSTEM_PYTHON} cannot import glad")
endif()
set(GLAD_OUT ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_OUT}/src/gl.c ${GLAD_OUT}/include/glad/gl.h
  COMMAND ${HALO_SYSTEM_PYTHON} -m glad --quiet --api gl:core=4.5 --extensions=
          --out-path ${GLAD_OUT} --reproducible c
  COMMENT "Generating the OpenGL 4.5 core loader (glad)"
  VERBATIM)
add_library(halo_glad STATIC ${GLAD_OUT}/src/gl.c)
target_include_directories(halo_glad PUBLIC ${GLAD_OUT}/include)
set_target_properties(halo_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
