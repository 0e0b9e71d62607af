# Embeds text files into a generated C++ source as a name -> text table (function
# halo::detail::<FUNC>()), so programs need no files at run time while shaders and presets stay
# real files in the repository.
function(halo_embed_files target func)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/Embedded_${func}.cpp)
  file(GLOB files CONFIGURE_DEPENDS ${ARGN})
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DFUNC=${func} "-DFILES=${files}"
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    COMMENT "Embedding ${func}"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
endfunction()

function(halo_embed_shaders target)
  halo_embed_files(${target} embeddedShaders ${PROJECT_SOURCE_DIR}/shaders/*.glsl
                   ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
                   ${PROJECT_SOURCE_DIR}/shaders/*.comp)
endfunction()
