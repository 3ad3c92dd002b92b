# facet-run's parts that need no device: the directive parser and command line, the binder on hand-built
# reflected layouts, and the reflected-layout -> BlockLayoutDesc converter (rhi/reflect).
add_executable(facet_run_tests TestDirectivesTest.cpp InputBinderTest.cpp ReflectedLayoutTest.cpp FileCheckTest.cpp)
target_link_libraries(facet_run_tests PRIVATE facet_run_binding facet_rhi_reflect facet_test_main)
facet_add_gtest(facet_run_tests)
