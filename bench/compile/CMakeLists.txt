# facet-bench-compile: for the forward pass and its material x light-environment variants, our front end,
# specialization and emission timed apart, against glslang's own time on the GLSL we emit.
add_executable(facet-bench-compile Main.cpp)
target_link_libraries(facet-bench-compile PRIVATE facet_compiler_api)
target_compile_definitions(facet-bench-compile PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
