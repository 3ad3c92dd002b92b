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

if(FACET_FUZZ)
  # Every target gets libFuzzer's coverage instrumentation and ASan+UBSan; the fuzz target alone links
  # -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt).
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FACET_FUZZ=ON needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  set(FACET_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${FACET_SANITIZER_FLAGS} -fsanitize=fuzzer-no-link)
  add_link_options(${FACET_SANITIZER_FLAGS})
endif()
