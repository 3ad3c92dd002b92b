#pragma once
// Procedural meshes for the built-in scene: unit-sized, centered at the origin, with uvs, normals, tangents.
#include <cstdint>

#include "facet/render/Scene.h"

namespace facet::render {

/// A UV sphere of the given radius (slices around y, stacks from pole to pole).
Primitive makeSphere(float radius, uint32_t slices, uint32_t stacks);

/// An axis-aligned box with the given half extents; each face has its own 0..1 uvs.
Primitive makeBox(const glm::vec3& halfExtents);

/// A torus around the y axis: ring radius major, tube radius minor.
Primitive makeTorus(float major, float minor, uint32_t ringSegments, uint32_t tubeSegments);

/// A capped cylinder along y from -halfHeight to +halfHeight.
Primitive makeCylinder(float radius, float halfHeight, uint32_t segments);

/// A plane in xz at y = 0 facing +y, size x size, uvs repeating uvRepeat times across.
Primitive makePlane(float size, float uvRepeat);

}  // namespace facet::render
