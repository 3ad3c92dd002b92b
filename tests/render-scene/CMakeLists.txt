# Scene loading tests.
# The scene model: the built-in scene, glTF files from assimp-testmodels (real and deliberately malformed),
# files corrupted on purpose, the mip chain, and the benchmark plot writer. Pure CPU.
add_executable(facet_render_scene_tests
  BuiltInSceneTest.cpp
  GltfLoaderTest.cpp
  MalformedGltfTest.cpp
  PlotTest.cpp
  MipChainTest.cpp
  TestFiles.cpp
  Corruption.cpp)
find_package(nlohmann_json 3 CONFIG REQUIRED)  # the tests read glTF JSON themselves to count independently
target_link_libraries(facet_render_scene_tests PRIVATE facet_render_scene facet_bench_plot facet_common nlohmann_json::nlohmann_json
                      facet_test_main)
target_compile_definitions(facet_render_scene_tests PRIVATE FACET_BUILD_DIR="${CMAKE_BINARY_DIR}")
facet_add_gtest(facet_render_scene_tests)
