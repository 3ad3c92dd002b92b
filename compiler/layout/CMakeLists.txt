# facet_compiler_layout: layout rules per target (std140, std430, scalar), type layouts, and the binding layout
# of parameter blocks and programs (docs/layout.md, docs/parameter-blocks.md). Depends on the checker only: the
# compiler never includes rhi/ or a graphics API header.
add_library(facet_compiler_layout STATIC
  src/LayoutRules.cpp
  src/TypeLayout.cpp
  src/BlockBindingLayout.cpp
  src/CombinedPairs.cpp
  src/ShaderParameters.cpp
  src/ProgramBindingLayout.cpp
  src/VertexInputs.cpp)
target_include_directories(facet_compiler_layout PUBLIC include)
target_link_libraries(facet_compiler_layout PUBLIC facet_compiler_sema)
