# Compiler settings shared by every target: warnings, ccache, sanitizers.
find_program(FACET_CCACHE ccache)
if(FACET_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${FACET_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${FACET_CCACHE})
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

if(FACET_SANITIZE)
  # glslang is built without RTTI, so the vptr check cannot work on its classes.
  set(FACET_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                            -fno-sanitize-recover=undefined)
  add_compile_options(${FACET_SANITIZER_FLAGS})
  add_link_options(${FACET_SANITIZER_FLAGS})
endif()
