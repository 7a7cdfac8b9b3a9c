# mog_embed_text(<out_cpp> <input> <namespace> <function>): generate a C++ source that
# defines `std::string_view <namespace>::<function>()` returning the file's text, so the
# binary carries its built-in data and runs from any directory.
#
# The bytes go into a char array, not a string literal: a literal longer than 65536
# characters is beyond what C++ compilers must support (clang's -Woverlength-strings,
# an error with -Werror), and the built-in ranking model alone is longer.
function(mog_embed_text out_cpp input ns fn)
  file(READ ${input} _hex HEX)
  # configure again when the file changes, so the binary never carries stale data.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${input})
  string(LENGTH "${_hex}" _digits)
  math(EXPR MOG_EMBED_SIZE "${_digits} / 2")
  # 16 bytes a line, each a character literal ('\x7b'): any byte, no narrowing.
  string(REPEAT "." 32 _line)
  string(REGEX REPLACE "(${_line})" "\\1\n" _lines "${_hex}")
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," MOG_EMBED_BYTES "${_lines}")
  set(MOG_EMBED_NAMESPACE ${ns})
  set(MOG_EMBED_FUNCTION ${fn})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/embed.cpp.in ${out_cpp} @ONLY)
endfunction()
