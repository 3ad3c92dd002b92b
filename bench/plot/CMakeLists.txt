# Plot and table writer for benchmarks.
# facet_bench_plot: grouped bar charts rasterized on the CPU (text from stb_easy_font) and written as PNG.
add_library(facet_bench_plot STATIC src/Plot.cpp src/Raster.cpp)
target_include_directories(facet_bench_plot PUBLIC include PRIVATE src)
target_link_libraries(facet_bench_plot PUBLIC facet_common PRIVATE PkgConfig::STB)
