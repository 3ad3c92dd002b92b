# facetc, the command-line compiler. Its option parsing and what a run does are a library, so tests run what
# the binary runs.
add_library(facet_compiler_driver STATIC src/Options.cpp src/FrontEnd.cpp src/Facetc.cpp)
target_include_directories(facet_compiler_driver PUBLIC src)
target_link_libraries(facet_compiler_driver PUBLIC facet_compiler_target_glsl facet_glslang facet_compiler_api facet_compiler_passes facet_compiler_lower facet_compiler_sema facet_compiler_parser facet_compiler_syntax)

add_executable(facetc src/main.cpp)
target_link_libraries(facetc PRIVATE facet_compiler_driver)
