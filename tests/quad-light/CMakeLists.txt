# Quad light tests: the light comes in by extension in one file (no other library file changes, the
# forward pass specializes with it, other variants stay byte-identical); its numbers on the CPU (the fit's
# math, the table, Monte Carlo references) and on every backend (a compute shader); the table is current.
add_executable(facet_quad_light_tests
  LtcMathTest.cpp
  QuadCases.cpp
  QuadLibrary.cpp
  QuadLightGpuTest.cpp
  QuadLightModuleTest.cpp
  QuadReference.cpp)
target_link_libraries(facet_quad_light_tests PRIVATE facet_ltc facet_compiler_api facet_rhi_reflect
                      facet_test_harness facet_test_main)
target_compile_definitions(facet_quad_light_tests PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
facet_add_gtest(facet_quad_light_tests)

# The LTC table module quad_light.slang imports is what facet-fit-ltc makes (regenerate: facet-fit-ltc --write FILE).
add_test(NAME QuadLight.LtcTableIsCurrent
         COMMAND facet-fit-ltc --check ${CMAKE_SOURCE_DIR}/shaderlib/lights/quad_light_ltc_table.slang)
