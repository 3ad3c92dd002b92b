# The parser's tests: unit tests per construct, golden AST dumps (golden/*.slang against *.ast), every parse
# diagnostic's test file (tests/diagnostics/parser), recovery and the nesting limit.
# FACET_UPDATE_GOLDEN=1 in the environment rewrites the expected files instead of comparing.
add_executable(facet_compiler_parser_tests
  AstTest.cpp
  ConvenienceParserTest.cpp
  DeclParserTest.cpp
  DiagnosticFilesTest.cpp
  ExprParserTest.cpp
  GenericsParserTest.cpp
  GoldenTest.cpp
  RecoveryTest.cpp
  StmtParserTest.cpp)
target_link_libraries(facet_compiler_parser_tests PRIVATE facet_compiler_parser facet_test_main)
target_compile_definitions(facet_compiler_parser_tests PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
facet_add_gtest(facet_compiler_parser_tests PROPERTIES TIMEOUT 120)
