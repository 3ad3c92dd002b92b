# facet_backend_gl: the OpenGL 4.5 core backend (EGL surfaceless, OSMesa, or a GLFW window's context).
# Every GL entry point is loaded at run time into GlFunctions; no gl* symbol is linked.
add_library(facet_backend_gl STATIC
  BufferGL.cpp
  CommandEncoderGL.cpp
  CommandReplayGL.cpp
  DeviceGL.cpp
  EglContext.cpp
  FramebufferCacheGL.cpp
  GlfwContext.cpp
  GlFunctions.cpp
  OsMesaContext.cpp
  ParameterBlockGL.cpp
  PipelineGL.cpp
  ProgramGL.cpp
  QueryPoolGL.cpp
  TextureGL.cpp
  UniformArenaGL.cpp)
target_include_directories(facet_backend_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(facet_backend_gl PUBLIC facet_rhi PRIVATE PkgConfig::EGL PkgConfig::OSMESA glfw)

