add_library(facet_backend_vulkan STATIC Stub.cpp)
target_include_directories(facet_backend_vulkan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(facet_backend_vulkan PUBLIC facet_rhi PRIVATE Vulkan::Vulkan)
