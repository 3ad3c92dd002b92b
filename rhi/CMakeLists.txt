# facet_rhi: the backend-neutral interfaces and their shared validation. No graphics API header is included.
add_library(facet_rhi STATIC
  src/BlockLayout.cpp
  src/CommandEncoder.cpp
  src/Device.cpp
  src/ParameterBlock.cpp
  src/Program.cpp
  src/Types.cpp)
add_library(facet::rhi ALIAS facet_rhi)
target_include_directories(facet_rhi PUBLIC include)
target_link_libraries(facet_rhi PUBLIC facet_common)

# facet_window: optional GLFW windows (only programs that open one link it).
add_library(facet_window STATIC window/src/Window.cpp)
target_include_directories(facet_window PUBLIC window/include)
target_link_libraries(facet_window PUBLIC facet_rhi PRIVATE glfw)

add_subdirectory(reflect)  # reflected layouts -> BlockLayoutDesc (needs the compiler's layout library)
