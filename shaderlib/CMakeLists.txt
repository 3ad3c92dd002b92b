# The shader library (in the language, under brdf/, materials/, lights/, scene/, designs/) and its C++ glue
# (facet_shaderlib): search paths, the type expressions a renderer specializes with, and mirrors of the
# library's structs for filling blocks.
add_library(facet_shaderlib STATIC
  glue/src/ShaderLibrary.cpp
  glue/src/LightEnvironment.cpp)
target_include_directories(facet_shaderlib PUBLIC glue/include)
target_link_libraries(facet_shaderlib PUBLIC facet_common)
# The library's modules are found in the source tree, by absolute path (no install step).
target_compile_definitions(facet_shaderlib PRIVATE FACET_SHADERLIB_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(tools)
