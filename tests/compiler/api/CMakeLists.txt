# The public compiler API (facet/compiler/Session.h): loading, finding entry points and types, block layouts of
# specialized generic types before any entry point is specialized, and compiling programs for every target.
add_executable(facet_compiler_api_tests SessionTest.cpp SessionCacheTest.cpp CompileProgramTest.cpp ReflectionJsonTest.cpp
               ReflectionJsonSchemaTest.cpp QualifiedEntryPointTest.cpp VertexInputsTest.cpp
               ModuleLayoutTest.cpp SpecializationParamsTest.cpp)
target_link_libraries(facet_compiler_api_tests PRIVATE facet_compiler_api facet_test_main nlohmann_json::nlohmann_json)
target_compile_definitions(facet_compiler_api_tests PRIVATE FACET_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
facet_add_gtest(facet_compiler_api_tests)

# facetc -reflection-json writes what the API's reflectionJson gives: the compute golden through the CLI.
add_test(NAME facetc.ReflectionJsonMatchesTheGolden
         COMMAND ${CMAKE_COMMAND} -DFACETC=$<TARGET_FILE:facetc>
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/golden/compute-buffers.slang
                 -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/compute-buffers.json
                 -DOUT=${CMAKE_BINARY_DIR}/test-output/facetc-compute-buffers.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/RunFacetcReflection.cmake)
set_tests_properties(facetc.ReflectionJsonMatchesTheGolden PROPERTIES LABELS compiler)

# facetc's emitted bindings and its reflection agree on a program whose globals come from several modules.
add_test(NAME facetc.BindingsAgreeWithReflectionAcrossModules
         COMMAND ${CMAKE_COMMAND} -DFACETC=$<TARGET_FILE:facetc>
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/binding-order/main.slang
                 -DOUT=${CMAKE_BINARY_DIR}/test-output/binding-order
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/RunBindingOrder.cmake)
set_tests_properties(facetc.BindingsAgreeWithReflectionAcrossModules PROPERTIES LABELS compiler)
