# The shader library (in the language) and its C++ glue (facet_shaderlib). Filled in by issue 5.
add_subdirectory(tools)
