# Front-end fuzzing (docs/fuzzing.md). FrontEndFuzzer.cpp is the libFuzzer entry point; it is built twice:
# - facet_fuzz_regressions (every build): with RegressionMain.cpp as main(), run by ctest over regressions/,
#   the minimized crashers and hangs the fuzzer found, so they stay fixed;
# - facet_frontend_fuzzer (FACET_FUZZ=ON, clang only): linked with -fsanitize=fuzzer; scripts/fuzz.sh runs it.
add_executable(facet_fuzz_regressions FrontEndFuzzer.cpp RegressionMain.cpp)
target_link_libraries(facet_fuzz_regressions PRIVATE facet_compiler_sema Threads::Threads)
add_test(NAME facet_fuzz_regressions
         COMMAND facet_fuzz_regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
# The program's own hang guard (120 s per input) fires first; this only bounds the whole run.
set_tests_properties(facet_fuzz_regressions PROPERTIES TIMEOUT 1800 LABELS "compiler;fuzz")

if(FACET_FUZZ)
  add_executable(facet_frontend_fuzzer FrontEndFuzzer.cpp)
  target_link_libraries(facet_frontend_fuzzer PRIVATE facet_compiler_sema)
  target_link_options(facet_frontend_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
