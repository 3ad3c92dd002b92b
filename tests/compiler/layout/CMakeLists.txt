# The layout stage's tests: the rules (cross-checked against host C++ structs), layouts of generic structs,
# block binding layouts and program layouts (docs/parameter-blocks.md's example). Sources are checked with the
# sema tests' helper.
add_executable(facet_compiler_layout_tests
  LayoutRulesTest.cpp
  GenericLayoutTest.cpp
  BlockBindingTest.cpp
  ProgramBindingTest.cpp)
target_include_directories(facet_compiler_layout_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../sema)
target_link_libraries(facet_compiler_layout_tests PRIVATE facet_compiler_layout facet_test_main)
facet_add_gtest(facet_compiler_layout_tests)
