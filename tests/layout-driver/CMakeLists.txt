# Layout tests against the drivers (docs/layout.md, "Checked against the drivers"): for every struct shape under
# shapes/, the offsets and strides reflection reports equal the GL driver's (gl-egl, and gl-osmesa when
# FACET_BACKENDS asks for it), the SPIR-V Offset/ArrayStride/MatrixStride decorations, and, for some shapes, a
# host C++ mirror struct.
add_executable(facet_layout_driver_tests
  DriverMembers.cpp
  GlDriver.cpp
  LayoutDriverTest.cpp
  MirrorStructTest.cpp
  ReflectedBuffers.cpp
  ShapeCorpus.cpp
  SpirvDecorations.cpp)
target_link_libraries(facet_layout_driver_tests PRIVATE facet_compiler_api facet_backend_gl facet_test_main)
target_compile_definitions(facet_layout_driver_tests PRIVATE
  FACET_LAYOUT_SHAPES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shapes"
  FACET_SHADERLIB_DIR="${CMAKE_SOURCE_DIR}/shaderlib")
facet_add_gtest(facet_layout_driver_tests)
