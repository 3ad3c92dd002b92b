# facet-render: the glTF forward renderer with three shading-system designs (docs/renderer.md). The library
# facet_render holds everything but main(), so the image tests and the benchmark drive the same code.
add_subdirectory(scene)

add_library(facet_render STATIC
  src/BlocksDesign.cpp
  src/DesignSupport.cpp
  src/GpuScene.cpp
  src/LightEnvironment.cpp
  src/MaterialBinding.cpp
  src/PreprocessorDesign.cpp
  src/RenderOptions.cpp
  src/Renderer.cpp
  src/ShaderSystem.cpp
  src/UberDesign.cpp)
target_include_directories(facet_render PUBLIC include)
target_link_libraries(facet_render PUBLIC facet_render_scene facet_rhi facet_compiler_api facet_rhi_reflect
                      facet_shaderlib facet_common glm::glm)

add_executable(facet-render src/main.cpp)
target_link_libraries(facet-render PRIVATE facet_render facet_backends facet_window)
