#pragma once
// glTF mesh primitives into Scene primitives: attributes validated and decoded, strips and fans turned into
// triangle lists, indices checked against the vertex count, normals and tangents completed.
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "facet/common/Result.h"
#include "facet/render/Scene.h"

namespace facet::render {

/// Most vertices (and separately indices) one scene may hold; bounds memory for files whose accessors are
/// reused by many primitives.
inline constexpr size_t kMaxSceneVertices = size_t(1) << 25;

/// For every glTF mesh, the scene primitive index of each of its primitives (-1 where one was skipped).
using MeshPrimitiveMap = std::vector<std::vector<int32_t>>;

/// Converts all meshes, appending to scene.primitives (and a default material when a primitive has none).
/// Points and lines are skipped with a warning. Errors carry "(mesh 'x' primitive 0 attribute NORMAL)".
Result<MeshPrimitiveMap> convertMeshes(const tinygltf::Model& model, Scene& scene);

}  // namespace facet::render
