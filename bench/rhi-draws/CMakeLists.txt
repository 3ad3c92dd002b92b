# facet-bench-rhi-draws: per-draw cost of the RHI against raw API calls on every backend. The raw floors use
# the backends' internal headers (to issue API calls on the same driver objects), so this links the backend
# libraries directly.
add_executable(facet-bench-rhi-draws Main.cpp DrawScene.cpp RhiModes.cpp RawVulkan.cpp RawGl.cpp)
target_link_libraries(facet-bench-rhi-draws PRIVATE facet_backends facet_backend_vulkan facet_backend_gl
                      facet_common Vulkan::Vulkan)
