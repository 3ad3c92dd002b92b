# facet_compiler_api: the compiler as a library (facet/compiler/Session.h, docs/compiler-api.md): load modules,
# find entry points and types, block layouts, compile specialized programs to GLSL and SPIR-V. Also the module
# finder facetc's front end shares (facet/compiler/api/ModuleFinder.h).
add_library(facet_compiler_api STATIC
  src/ModuleFinder.cpp
  src/Session.cpp
  src/DefaultMatrixLayout.cpp
  src/ProgramCompiler.cpp
  src/SpecializationParams.cpp
  src/JsonWriter.cpp
  src/ReflectionJson.cpp
  src/SlangShapeJson.cpp)
target_include_directories(facet_compiler_api PUBLIC include)
target_link_libraries(facet_compiler_api PUBLIC facet_compiler_target_glsl facet_glslang facet_compiler_layout
                      facet_compiler_passes facet_compiler_lower facet_compiler_sema facet_compiler_parser
                      facet_compiler_syntax)
