# Compiler settings shared by every mog target.

# No floating-point contraction: results (ranked candidate lists, plans) must be
# bit-identical across builds and machines of the same architecture.
add_compile_options(-ffp-contract=off)

if(MOG_SANITIZE OR MOG_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MOG_FUZZ)
  # coverage instrumentation everywhere; the fuzz target itself links libFuzzer. The
  # tests of such a build run on the same instrumented code (scripts/test.sh).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# mog_warnings(<target>): warnings (and, with MOG_WERROR, errors) on mog's own code only.
function(mog_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
    -Wno-missing-field-initializers)  # designated initializers leave defaults on purpose
  if(MOG_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
