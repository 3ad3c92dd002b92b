add_executable(facet_compiler_driver_tests OptionsTest.cpp DiagnosticCoverageTest.cpp DriverGoldenTest.cpp)
target_link_libraries(facet_compiler_driver_tests PRIVATE facet_compiler_driver facet_test_main)
target_compile_definitions(facet_compiler_driver_tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
facet_add_gtest(facet_compiler_driver_tests)

# facetc as a process: every command-line option and error through the real binary.
add_executable(facet_facetc_cli_tests FacetcCliTest.cpp)
target_link_libraries(facet_facetc_cli_tests PRIVATE facet_glslang facet_test_main)
target_compile_definitions(facet_facetc_cli_tests PRIVATE FACET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FACETC_PATH="$<TARGET_FILE:facetc>" FACET_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
add_dependencies(facet_facetc_cli_tests facetc)
facet_add_gtest(facet_facetc_cli_tests)
