# Runs one compute corpus file through facet-run on every requested backend and compares each output with the
# file's .expected words, byte for byte. The backends are FACET_BACKENDS (comma-separated, read when the test
# runs, like the GPU harness) or all three; a backend that cannot start fails the test, it is never skipped.
#
#   cmake -DFACET_RUN=<facet-run> -DSOURCE=<file.slang> -DEXPECTED=<file.expected> -DMODULES=<dir>
#         [-DEXPECT_ERROR=<text>] -P RunComputeTest.cmake
#
# With EXPECT_ERROR the run must fail instead, with stderr containing that text (facet-run's own error paths).
if(DEFINED ENV{FACET_BACKENDS} AND NOT "$ENV{FACET_BACKENDS}" STREQUAL "")
  string(REPLACE "," ";" backends "$ENV{FACET_BACKENDS}")
else()
  set(backends vulkan gl-egl gl-osmesa)
endif()

get_filename_component(name "${SOURCE}" NAME_WE)
set(failures "")

if(DEFINED EXPECT_ERROR)
  list(GET backends 0 backend)
  execute_process(COMMAND "${FACET_RUN}" --backend ${backend} -I "${MODULES}" "${SOURCE}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${name}: facet-run succeeded but should have failed with '${EXPECT_ERROR}'")
  endif()
  string(FIND "${err}" "${EXPECT_ERROR}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${name}: the error does not mention '${EXPECT_ERROR}'; stderr was:\n${err}")
  endif()
  if(err MATCHES "Segmentation|Aborted|terminate called|Assertion")
    message(FATAL_ERROR "${name}: facet-run crashed instead of reporting an error:\n${err}")
  endif()
  message(STATUS "${name}: failed as expected: ${err}")
  return()
endif()

file(READ "${EXPECTED}" expected)
string(REGEX REPLACE "\n$" "" expectedLines "${expected}")
string(REPLACE "\n" ";" expectedLines "${expectedLines}")
list(LENGTH expectedLines expectedCount)

foreach(backend IN LISTS backends)
  execute_process(COMMAND "${FACET_RUN}" --backend ${backend} -I "${MODULES}" "${SOURCE}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(APPEND failures "\n[${backend}] facet-run failed (exit ${rc}):\n${err}")
    continue()
  endif()
  if(out STREQUAL expected)
    message(STATUS "[${backend}] ${name}: ${expectedCount} words match")
    continue()
  endif()
  # A readable difference: every word that differs, with its index, and any missing or extra words.
  string(REGEX REPLACE "\n$" "" actualLines "${out}")
  string(REPLACE "\n" ";" actualLines "${actualLines}")
  list(LENGTH actualLines actualCount)
  set(diff "")
  set(count ${expectedCount})
  if(actualCount GREATER count)
    set(count ${actualCount})
  endif()
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    set(want "(none)")
    set(got "(none)")
    if(i LESS expectedCount)
      list(GET expectedLines ${i} want)
    endif()
    if(i LESS actualCount)
      list(GET actualLines ${i} got)
    endif()
    if(NOT want STREQUAL got)
      string(APPEND diff "\n    word ${i}: expected ${want}, got ${got}")
    endif()
  endforeach()
  string(APPEND failures "\n[${backend}] output differs from ${name}.expected (${actualCount} words, expected ${expectedCount}):${diff}")
endforeach()

if(NOT failures STREQUAL "")
  message(FATAL_ERROR "${name}:${failures}")
endif()
