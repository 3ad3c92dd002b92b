# Shader library tests: every module checks cleanly, a matrix of specializations of the three designs compiles
# for Vulkan (SPIR-V, spirv-val) and OpenGL (GLSL linked by glslang), specialization removes the terms a
# variant leaves out, the glue's type expressions resolve, the C++ mirrors match reflection, and no blocks-design
# fragment branches on block data alone.
add_executable(facet_shaderlib_tests
  ShaderlibTestUtil.cpp
  ModulesTest.cpp
  VariantMatrixTest.cpp
  SpecializationTest.cpp
  MirrorLayoutTest.cpp
  GlueTest.cpp
  BlockBranchAnalysis.cpp
  BlockBranchTest.cpp)
# SPIRV-Tools-opt is found once in cmake/Dependencies.cmake; the branch analysis runs its optimizer first
target_link_libraries(facet_shaderlib_tests PRIVATE facet_compiler_api facet_shaderlib facet_test_main SPIRV-Tools-opt)
target_compile_definitions(facet_shaderlib_tests PRIVATE FACETC_PATH="$<TARGET_FILE:facetc>")
add_dependencies(facet_shaderlib_tests facetc)
facet_add_gtest(facet_shaderlib_tests)

# The BxDFs and lights evaluated on the GPU (a compute shader through facet-run, every backend) against values
# computed independently in Python.
find_package(Python3 COMPONENTS Interpreter)
if(TARGET facet-run AND Python3_Interpreter_FOUND)
  set(FACET_SHADERLIB_DIR ${CMAKE_SOURCE_DIR}/shaderlib)
  add_test(NAME shaderlib.BrdfValuesOnGpu
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gpu/check_brdf_values.py $<TARGET_FILE:facet-run>
                   ${CMAKE_CURRENT_SOURCE_DIR}/gpu/brdf_values.slang ${FACET_SHADERLIB_DIR}/brdf
                   ${FACET_SHADERLIB_DIR}/materials ${FACET_SHADERLIB_DIR}/lights ${FACET_SHADERLIB_DIR}/scene)
  set_tests_properties(shaderlib.BrdfValuesOnGpu PROPERTIES LABELS shaderlib ENVIRONMENT "${FACET_DRIVER_ENV}" TIMEOUT 120)
endif()
