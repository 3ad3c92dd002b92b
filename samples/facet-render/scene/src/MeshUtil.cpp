// Flat normals and tangent generation.
#include "MeshUtil.h"

#include <cmath>

namespace facet::render {

namespace {

bool isFiniteVec(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

glm::vec3 orthogonalTo(const glm::vec3& n) {
    // Cross with the axis least aligned with n: never near-parallel, so the result is well conditioned.
    glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(n, axis));
}

void orthonormalizeVertex(Vertex& vertex) {
    float len = glm::length(vertex.normal);
    vertex.normal = (isFiniteVec(vertex.normal) && len > 1e-12f) ? vertex.normal / len : glm::vec3(0, 1, 0);
    glm::vec3 t(vertex.tangent);
    t = isFiniteVec(t) ? t - vertex.normal * glm::dot(vertex.normal, t) : glm::vec3(0.0f);
    float tlen = glm::length(t);
    t = tlen > 1e-6f ? t / tlen : orthogonalTo(vertex.normal);
    float w = vertex.tangent.w < 0.0f ? -1.0f : 1.0f;
    vertex.tangent = glm::vec4(t, w);
}

void computeFlatNormals(Primitive& primitive) {
    std::vector<Vertex> flat;
    flat.reserve(primitive.indices.size());
    for (size_t i = 0; i + 2 < primitive.indices.size(); i += 3) {
        Vertex a = primitive.vertices[primitive.indices[i]];
        Vertex b = primitive.vertices[primitive.indices[i + 1]];
        Vertex c = primitive.vertices[primitive.indices[i + 2]];
        glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
        float len = glm::length(n);
        n = (isFiniteVec(n) && len > 1e-30f) ? n / len : glm::vec3(0, 1, 0);
        a.normal = b.normal = c.normal = n;
        flat.push_back(a);
        flat.push_back(b);
        flat.push_back(c);
    }
    primitive.vertices = std::move(flat);
    primitive.indices.resize(primitive.vertices.size());
    for (size_t i = 0; i < primitive.indices.size(); ++i) primitive.indices[i] = uint32_t(i);
}

void computeTangents(Primitive& primitive) {
    size_t count = primitive.vertices.size();
    std::vector<glm::vec3> tan(count, glm::vec3(0.0f)), bitan(count, glm::vec3(0.0f));
    for (size_t i = 0; i + 2 < primitive.indices.size(); i += 3) {
        uint32_t i0 = primitive.indices[i], i1 = primitive.indices[i + 1], i2 = primitive.indices[i + 2];
        const Vertex& v0 = primitive.vertices[i0];
        const Vertex& v1 = primitive.vertices[i1];
        const Vertex& v2 = primitive.vertices[i2];
        glm::vec3 e1 = v1.position - v0.position, e2 = v2.position - v0.position;
        glm::vec2 d1 = v1.uv - v0.uv, d2 = v2.uv - v0.uv;
        float det = d1.x * d2.y - d2.x * d1.y;
        if (!(std::abs(det) > 1e-20f)) continue;  // degenerate uvs: this triangle says nothing about tangents
        float r = 1.0f / det;
        // Not normalized per triangle: larger triangles weigh more, which is the usual area weighting.
        glm::vec3 t = (e1 * d2.y - e2 * d1.y) * r;
        glm::vec3 b = (e2 * d1.x - e1 * d2.x) * r;
        if (!isFiniteVec(t) || !isFiniteVec(b)) continue;
        for (uint32_t k : {i0, i1, i2}) {
            tan[k] += t;
            bitan[k] += b;
        }
    }
    for (size_t k = 0; k < count; ++k) {
        Vertex& v = primitive.vertices[k];
        orthonormalizeVertex(v);  // the normal first, so Gram-Schmidt runs against a unit normal
        glm::vec3 t = tan[k] - v.normal * glm::dot(v.normal, tan[k]);
        float len = glm::length(t);
        if (isFiniteVec(t) && len > 1e-12f) {
            t /= len;
            float w = glm::dot(glm::cross(v.normal, t), bitan[k]) < 0.0f ? -1.0f : 1.0f;
            v.tangent = glm::vec4(t, w);
        } else {
            v.tangent = glm::vec4(orthogonalTo(v.normal), 1.0f);
        }
    }
}

}  // namespace facet::render
