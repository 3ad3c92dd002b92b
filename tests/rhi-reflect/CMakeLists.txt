# Block cursors by field path, type IDs and the variant cache. The CPU tests create blocks on the null device
# of the unit tests; the GPU tests (block cursors, the createProgram bridge) run on every backend in FACET_BACKENDS.
add_executable(facet_rhi_reflect_tests
  BlockCursorTest.cpp
  BlockCursorErrorTest.cpp
  BlockCursorGpuTest.cpp
  CreateProgramGpuTest.cpp
  VariantCacheTest.cpp
  ../unit/NullDevice.cpp)
target_link_libraries(facet_rhi_reflect_tests PRIVATE facet_rhi_reflect facet_compiler_api facet_test_harness
                      facet_test_main)
facet_add_gtest(facet_rhi_reflect_tests)
