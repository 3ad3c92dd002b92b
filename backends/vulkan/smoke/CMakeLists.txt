# THROWAWAY smoke program for the Vulkan backend (not the test suite; tests/ is written separately).
add_executable(facet_vk_smoke Smoke.cpp)
target_link_libraries(facet_vk_smoke PRIVATE facet_backends facet_backend_vulkan facet_glslang facet_window Vulkan::Vulkan)
add_executable(facet_vk_bench Bench.cpp)
target_link_libraries(facet_vk_bench PRIVATE facet_backends facet_backend_vulkan facet_glslang Vulkan::Vulkan)
