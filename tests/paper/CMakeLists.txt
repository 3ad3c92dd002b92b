# The paper's listings on the GPU: forwardPass specialized for several (material, light environment) pairs,
# compiled through the compiler API and rendered on every requested backend; the images must agree.
add_executable(facet_paper_render_tests PaperRenderTest.cpp BlockFiller.cpp)
target_link_libraries(facet_paper_render_tests PRIVATE facet_compiler_api facet_rhi_reflect facet_test_harness
                      facet_test_main)
target_compile_definitions(facet_paper_render_tests PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
facet_add_gtest(facet_paper_render_tests)
