# mog_embed_text(<out_cpp> <input> <namespace> <function>): generate a C++ source that
# defines `std::string_view <namespace>::<function>()` returning the file's text, so the
# binary carries its built-in data and runs from any directory.
function(mog_embed_text out_cpp input ns fn)
  file(READ ${input} MOG_EMBED_CONTENT)
  # re-embed when the data file changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${input})
  string(FIND "${MOG_EMBED_CONTENT}" ")mog_embed\"" bad)
  if(NOT bad EQUAL -1)
    message(FATAL_ERROR "${input} contains the raw-string delimiter used for embedding")
  endif()
  set(MOG_EMBED_NAMESPACE ${ns})
  set(MOG_EMBED_FUNCTION ${fn})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/embed.cpp.in ${out_cpp} @ONLY)
endfunction()
