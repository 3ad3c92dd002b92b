add_library(facet_glslang STATIC src/GlslToSpirv.cpp src/GlslOpenGlCheck.cpp src/SpirvValidator.cpp src/SpirvDisassembler.cpp
                          src/SpirvOptimizer.cpp)
add_library(facet::glslang ALIAS facet_glslang)
target_include_directories(facet_glslang PUBLIC include)
target_link_libraries(facet_glslang
  PUBLIC facet_common
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-opt SPIRV-Tools-static)
