# The API backends, and facet_backends: the library that provides rhi::createDevice for every backend, plus
# programs from hand-written GLSL for code that does not use the Facet compiler (the RHI demo, RHI tests and
# benchmarks).
add_subdirectory(vulkan)
add_subdirectory(gl)

add_library(facet_backends STATIC DeviceFactory.cpp GlslProgram.cpp)
add_library(facet::backends ALIAS facet_backends)
target_include_directories(facet_backends PUBLIC include)
target_link_libraries(facet_backends PUBLIC facet_rhi PRIVATE facet_backend_vulkan facet_backend_gl facet_glslang)
