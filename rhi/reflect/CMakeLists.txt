# facet_rhi_reflect: the glue from the compiler's reflection to the RHI. Reflected block layouts (the compiler's
# BlockBindingLayout) as rhi::BlockLayoutDesc; block cursors that fill a ParameterBlock by field path, checked
# against the reflected types; small type IDs and the pipeline-variant cache keyed by them (docs/block-cursor.md);
# createProgram, the one bridge from a CompiledProgram to an RHI program and its block layouts (docs/rhi.md).
# A library of its own so facet_rhi stays free of the compiler; programs that compile shaders with the Facet
# compiler and run them through the RHI link it (facet-run, the renderer's glue).
add_library(facet_rhi_reflect STATIC
  src/BlockCursor.cpp
  src/BlockCursorResources.cpp
  src/ReflectedLayout.cpp
  src/ReflectedProgram.cpp
  src/TypeIds.cpp
  src/VertexAttributes.cpp)
target_include_directories(facet_rhi_reflect PUBLIC include)
target_link_libraries(facet_rhi_reflect PUBLIC facet_rhi facet_compiler_layout facet_compiler_api)
