# The scene model and glTF loader.
# facet_render_scene: the renderer's Scene model (plain data, glm types), the glTF 2.0 loader (Debian's shared
# tinygltf, so no TINYGLTF_IMPLEMENTATION here; its JSON is validated first with nlohmann-json) and the built-in
# procedural scene. Pure CPU.
find_package(nlohmann_json 3 CONFIG REQUIRED)  # nlohmann_json::nlohmann_json (header only)

add_library(facet_render_scene STATIC
  src/Scene.cpp
  src/MeshUtil.cpp
  src/MeshGen.cpp
  src/ProceduralTextures.cpp
  src/MipChain.cpp
  src/BuiltInScene.cpp
  src/DefaultView.cpp
  src/GlbContainer.cpp
  src/GltfSchema.cpp
  src/GltfAccessors.cpp
  src/GltfMaterials.cpp
  src/GltfMeshes.cpp
  src/GltfNodes.cpp
  src/GltfLoader.cpp)
target_include_directories(facet_render_scene PUBLIC include PRIVATE src)
target_link_libraries(facet_render_scene
  PUBLIC facet_common glm::glm
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json PkgConfig::STB)
