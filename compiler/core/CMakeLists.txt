# facet_compiler_core: source files, locations and diagnostics, shared by every compiler phase.
add_library(facet_compiler_core STATIC src/SourceManager.cpp src/Diagnostics.cpp)
target_include_directories(facet_compiler_core PUBLIC include)
target_link_libraries(facet_compiler_core PUBLIC facet_common)
