# facet_compiler_target_glsl: specialized IR + binding layout -> GLSL for Vulkan and for OpenGL 4.5
# (GlslEmitter.h), and the texture-sampler uses the GL pairing of layout/ is fed from.
add_library(facet_compiler_target_glsl STATIC
  src/GlslEmitter.cpp
  src/GlslNames.cpp
  src/GlslTypes.cpp
  src/GlslDecls.cpp
  src/GlslBindings.cpp
  src/GlslStmts.cpp
  src/GlslExprs.cpp
  src/GlslStores.cpp
  src/GlslIntrinsics.cpp
  src/GlslLibraryIntrinsics.cpp
  src/GlslWaveGl.cpp
  src/GlslResourceCalls.cpp
  src/GlslIntegerMatrices.cpp
  src/TextureSamplerUses.cpp)
target_include_directories(facet_compiler_target_glsl PUBLIC include)
target_link_libraries(facet_compiler_target_glsl PUBLIC facet_compiler_passes facet_compiler_layout facet_compiler_ir)
