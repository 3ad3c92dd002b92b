#pragma once
// Invariants every Scene must satisfy, whether built in or loaded: checked by several test files.
#include "facet/render/Scene.h"

namespace facet::render {

/// Every index valid, primitives are triangle lists, materials and images well formed.
void expectSceneConsistent(const Scene& scene);

/// Normals and tangents unit length, tangents orthogonal to normals, w = +-1, everything finite.
void expectVerticesOrthonormal(const Primitive& primitive);

/// Every vertex of every draw lies inside the scene's bounds (with a small tolerance).
void expectBoundsContainDraws(const Scene& scene);

}  // namespace facet::render
