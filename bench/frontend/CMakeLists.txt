# facet-bench-frontend: preprocess + parse + check throughput on a generated module and the shader library,
# and facetc's start-up time and peak memory.
add_executable(facet-bench-frontend Main.cpp ModuleGenerator.cpp)
target_link_libraries(facet-bench-frontend PRIVATE facet_compiler_driver)
target_compile_definitions(facet-bench-frontend PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           FACET_FACETC_PATH="$<TARGET_FILE:facetc>")
add_dependencies(facet-bench-frontend facetc)
