# facet_rhi_reflect: reflected block layouts (the compiler's BlockBindingLayout) as rhi::BlockLayoutDesc. A
# library of its own so facet_rhi stays free of the compiler; programs that compile shaders with the Facet
# compiler and run them through the RHI link it (facet-run, the renderer's glue).
add_library(facet_rhi_reflect STATIC src/ReflectedLayout.cpp)
target_include_directories(facet_rhi_reflect PUBLIC include)
target_link_libraries(facet_rhi_reflect PUBLIC facet_rhi facet_compiler_layout)
