# facet-run: runs a compute .slang file on one backend and prints the buffers its //TEST_INPUT comments mark
# `out` (tests/compute is its corpus). Split so unit tests need neither a device nor the whole compiler:
#   facet_run_directives  the directive parser and the command line
#   facet_run_binding     directives -> bytes and buffers at the places a reflected layout gives
#   facet-run             compile (compiler API), create RHI objects (rhi/reflect), dispatch, print
add_library(facet_run_directives STATIC TestDirectives.cpp TestValues.cpp TestCommand.cpp FileCheck.cpp RunOptions.cpp)
target_include_directories(facet_run_directives PUBLIC .)
target_link_libraries(facet_run_directives PUBLIC facet_rhi facet_common facet_compiler_driver)

add_library(facet_run_binding STATIC InputBinder.cpp UniformPath.cpp WordPrinter.cpp TextureContent.cpp)
target_link_libraries(facet_run_binding PUBLIC facet_run_directives facet_compiler_layout)

if(TARGET facet_compiler_api)
  add_executable(facet-run FacetRun.cpp ProgramRunner.cpp)
  target_link_libraries(facet-run PRIVATE facet_run_binding facet_rhi_reflect facet_compiler_api facet_backends
                                          facet_common)
endif()
