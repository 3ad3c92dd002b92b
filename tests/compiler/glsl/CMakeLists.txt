# The GLSL back end's tests: goldens of emitted GLSL for both flavours (FACET_UPDATE_GOLDEN=1 rewrites them),
# each Vulkan output compiled by glslang and checked by spirv-val, each GL output compiled by glslang as an
# OpenGL 4.5 core shader; the target passes on IR text before and after; E0002 for what is not supported.
add_executable(facet_compiler_glsl_tests GlslGoldenTest.cpp FacetcMatchesSessionTest.cpp TargetPassesTest.cpp GlslDiagnosticsTest.cpp
               LayoutAgreementTest.cpp StmtsDiagnosticsTest.cpp
               MembersUnsupportedTest.cpp CoreTypesDiagnosticsTest.cpp ByteAddressUnsupportedTest.cpp
               ResourcesDiagnosticsTest.cpp)
target_include_directories(facet_compiler_glsl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../sema)
target_link_libraries(facet_compiler_glsl_tests PRIVATE facet_compiler_driver facet_compiler_target_glsl facet_glslang
                      facet_test_main)
target_compile_definitions(facet_compiler_glsl_tests PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           FACET_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
facet_add_gtest(facet_compiler_glsl_tests)
