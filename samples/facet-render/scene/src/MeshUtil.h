#pragma once
// Vertex attribute completion shared by the loader and the procedural meshes: flat normals and tangents.
#include "facet/render/Scene.h"

namespace facet::render {

/// Replaces every triangle's vertices by unshared copies with the face normal (for files without normals).
/// Degenerate triangles get +Y so the normal stays unit length.
void computeFlatNormals(Primitive& primitive);

/// Computes per-vertex tangents from positions, normals and uvs: per-triangle accumulation of the uv-space
/// derivative, Gram-Schmidt against the normal, handedness from the bitangent. Vertices whose uvs are
/// degenerate get an arbitrary unit tangent orthogonal to the normal (w = +1).
void computeTangents(Primitive& primitive);

/// Makes normal unit length (+Y if it is zero or not finite) and tangent unit, orthogonal to it, w = +-1.
void orthonormalizeVertex(Vertex& vertex);

/// An arbitrary unit vector orthogonal to the unit vector n.
glm::vec3 orthogonalTo(const glm::vec3& n);

}  // namespace facet::render
