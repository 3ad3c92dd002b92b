# facet_backend_vulkan: the Vulkan implementation of the RHI (DeviceVk and friends). Headless by default;
# GLFW is used only when a device is created for a window.
add_library(facet_backend_vulkan STATIC
  BlockLayoutVk.cpp
  BufferVk.cpp
  CommandEncoderVk.cpp
  DescriptorAllocatorVk.cpp
  DeviceVk.cpp
  DeviceVkQueue.cpp
  DeviceVkResources.cpp
  ParameterBlockVk.cpp
  PipelineVk.cpp
  ProgramVk.cpp
  QueryPoolVk.cpp
  SwapchainVk.cpp
  TextureVk.cpp
  UniformArenaVk.cpp
  VkCommon.cpp)
target_include_directories(facet_backend_vulkan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(facet_backend_vulkan PUBLIC facet_rhi PRIVATE Vulkan::Vulkan facet_glslang glfw)
