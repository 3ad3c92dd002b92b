#pragma once
// The built-in procedural scene: a ground plane and a grid of objects with materials of every kind and
// lights of every type, deterministic for a given seed. Benchmarks use it with many objects (shared meshes,
// one draw per object).
#include <cstdint>

#include "facet/render/Scene.h"

namespace facet::render {

/// What the built-in scene contains.
struct BuiltInSceneOptions {
    uint32_t objectCount = 64;  ///< objects on the grid (the ground plane is extra); any count stays in view
    uint32_t seed = 1;          ///< varies the object kinds, materials and placement jitter
};

/// Builds the scene: draws = objectCount + 1 (ground), 1 directional, 4 point, 2 spot, 1 quad and 1 ambient
/// light, one camera framing the grid. The same options always give the same scene.
Scene builtInScene(const BuiltInSceneOptions& options = {});

}  // namespace facet::render
