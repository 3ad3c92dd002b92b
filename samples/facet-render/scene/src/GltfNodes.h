#pragma once
// The glTF node tree flattened into draws, cameras and lights with world transforms.
#include <tiny_gltf.h>

#include "GltfMeshes.h"
#include "facet/common/Result.h"
#include "facet/render/Scene.h"

namespace facet::render {

/// Deepest node nesting accepted (the walk is recursive; real files stay far below this).
inline constexpr int kMaxNodeDepth = 512;

/// Walks the default scene (or scene 0, or every root node when the file has no scenes) and appends a draw
/// per primitive instance, a camera per camera node and a light per KHR_lights_punctual node. Node cycles,
/// nodes with two parents, too deep trees and dangling indices are errors.
Status placeNodes(const tinygltf::Model& model, const MeshPrimitiveMap& meshes, Scene& scene);

}  // namespace facet::render
