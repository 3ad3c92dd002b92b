# The semantic checker's tests: the type system and builtins (no parser needed), the checker on source text,
# the paper's listings, the accept corpus (tests/compiler/sema/accept), and the reject corpus in tests/diagnostics/sema (FACET_UPDATE_GOLDEN=1 rewrites it).
add_executable(facet_compiler_sema_tests
  TypeTest.cpp
  BuiltinsTest.cpp
  CheckerTest.cpp
  GenericsTest.cpp
  DiagnosticGoldenTest.cpp
  RobustnessTest.cpp
  ModulesTest.cpp
  AcceptCorpusTest.cpp)
# The accept corpus runs through the driver's front end, as facetc runs it (module search path included).
target_link_libraries(facet_compiler_sema_tests PRIVATE facet_compiler_sema facet_compiler_driver facet_test_main)
target_compile_definitions(facet_compiler_sema_tests PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
facet_add_gtest(facet_compiler_sema_tests)
