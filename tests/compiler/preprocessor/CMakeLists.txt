# The preprocessor's tests: one file per concern, and the golden corpus of tests/diagnostics/preprocessor
# (FACET_UPDATE_GOLDEN=1 rewrites its .expected files).
add_executable(facet_compiler_preprocessor_tests
  PreprocessorTestUtil.cpp
  MacroTest.cpp
  ConditionalTest.cpp
  IncludeTest.cpp
  DirectiveTest.cpp
  LimitTest.cpp
  RobustnessTest.cpp
  GoldenTest.cpp)
target_link_libraries(facet_compiler_preprocessor_tests PRIVATE facet_compiler_syntax facet_test_main)
target_compile_definitions(facet_compiler_preprocessor_tests PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
facet_add_gtest(facet_compiler_preprocessor_tests)
