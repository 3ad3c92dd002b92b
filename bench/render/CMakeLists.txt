# facet-bench-render: the three designs (uber, preprocessor, blocks) at 100, 1,000 and 10,000 draws on every
# backend: CPU encode, submit-to-idle, GPU time, variant lookup, compile time; table, JSON and a PNG plot.
add_executable(facet-bench-render Main.cpp)
target_link_libraries(facet-bench-render PRIVATE facet_render facet_backends facet_bench_plot)
