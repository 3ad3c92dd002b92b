# The IR's tests: the validator on hand-built modules, `--emit=ir` goldens (FACET_UPDATE_GOLDEN=1 rewrites
# them) and specialization through the driver.
add_executable(facet_compiler_ir_tests IrValidatorTest.cpp IrGoldenTest.cpp SpecializeTest.cpp)
target_link_libraries(facet_compiler_ir_tests PRIVATE facet_compiler_driver facet_test_main)
target_compile_definitions(facet_compiler_ir_tests PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           FACET_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
facet_add_gtest(facet_compiler_ir_tests)
