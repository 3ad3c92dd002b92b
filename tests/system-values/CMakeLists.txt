# Vertex and fragment system values on the GPU: one program drawn on every requested backend, its pixels
# checked against what the values must be and against the other backends.
add_executable(facet_system_values_render_tests SystemValuesRenderTest.cpp LexcoreVertexIdRenderTest.cpp)
target_link_libraries(facet_system_values_render_tests PRIVATE facet_compiler_api facet_rhi_reflect facet_test_harness
                      facet_test_main)
facet_add_gtest(facet_system_values_render_tests)
