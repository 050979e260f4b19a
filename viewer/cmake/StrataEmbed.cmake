# strata_embed_text(<target> <function> <file>): compiles <file>'s text into <target> as
# `std::string strata::viewer::detail::<function>()`, regenerated when the file changes.
function(strata_embed_text target name input)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded/${name}.cpp)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DNAME=${name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${input} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding ${input}" VERBATIM)
  target_sources(${target} PRIVATE ${output})
endfunction()
