// Procedural meshes. Tangents come from computeTangents so they follow the same convention as loaded files.
#include "MeshGen.h"

#include <cmath>

#include "MeshUtil.h"

namespace facet::render {

namespace {

constexpr float kTwoPi = 6.28318530718f;
constexpr float kPiF = 3.14159265359f;

Vertex vertex(const glm::vec3& p, const glm::vec3& n, const glm::vec2& uv) {
    return Vertex{p, n, uv, glm::vec4(0.0f)};
}

// Triangles of a (columns+1) x (rows+1) vertex grid laid out row by row, counter-clockwise seen from outside
// when u grows to the right and v grows downward on the outside surface.
void gridIndices(Primitive& prim, uint32_t base, uint32_t columns, uint32_t rows) {
    for (uint32_t r = 0; r < rows; ++r)
        for (uint32_t c = 0; c < columns; ++c) {
            uint32_t a = base + r * (columns + 1) + c, b = a + 1, d = a + columns + 1, e = d + 1;
            prim.indices.insert(prim.indices.end(), {a, d, b, b, d, e});
        }
}

Primitive finish(Primitive prim) {
    computeTangents(prim);
    return prim;
}

}  // namespace

Primitive makeSphere(float radius, uint32_t slices, uint32_t stacks) {
    Primitive prim;
    for (uint32_t s = 0; s <= stacks; ++s) {
        float v = float(s) / float(stacks), theta = v * kPiF;
        for (uint32_t i = 0; i <= slices; ++i) {
            float u = float(i) / float(slices), phi = u * kTwoPi;
            // phi runs clockwise seen from +y so that u grows to the right seen from outside.
            glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            prim.vertices.push_back(vertex(n * radius, n, {u, v}));
        }
    }
    gridIndices(prim, 0, slices, stacks);
    return finish(std::move(prim));
}

Primitive makeBox(const glm::vec3& h) {
    Primitive prim;
    // Each face: normal, then the directions of u and v (v grows downward on the face seen from outside).
    const glm::vec3 faces[6][3] = {{{1, 0, 0}, {0, 0, -1}, {0, -1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
                                   {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}},   {{0, -1, 0}, {1, 0, 0}, {0, 0, -1}},
                                   {{0, 0, 1}, {1, 0, 0}, {0, -1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}}};
    for (const auto& face : faces) {
        uint32_t base = uint32_t(prim.vertices.size());
        for (int r = 0; r <= 1; ++r)
            for (int c = 0; c <= 1; ++c) {
                glm::vec3 p = face[0] + face[1] * (c ? 1.0f : -1.0f) + face[2] * (r ? 1.0f : -1.0f);
                prim.vertices.push_back(vertex(p * h, face[0], {float(c), float(r)}));
            }
        gridIndices(prim, base, 1, 1);
    }
    return finish(std::move(prim));
}

Primitive makeTorus(float major, float minor, uint32_t ringSegments, uint32_t tubeSegments) {
    Primitive prim;
    for (uint32_t t = 0; t <= tubeSegments; ++t) {
        float v = float(t) / float(tubeSegments), beta = v * kTwoPi;
        for (uint32_t r = 0; r <= ringSegments; ++r) {
            float u = float(r) / float(ringSegments), alpha = u * kTwoPi;
            glm::vec3 radial(std::sin(alpha), 0.0f, std::cos(alpha));
            // beta starts at the top of the tube and goes outward, so v grows downward on the outside.
            glm::vec3 n = radial * std::sin(beta) + glm::vec3(0, 1, 0) * std::cos(beta);
            prim.vertices.push_back(vertex(radial * major + n * minor, n, {u, v}));
        }
    }
    gridIndices(prim, 0, ringSegments, tubeSegments);
    return finish(std::move(prim));
}

Primitive makeCylinder(float radius, float halfHeight, uint32_t segments) {
    Primitive prim;
    for (int row = 0; row <= 1; ++row)
        for (uint32_t i = 0; i <= segments; ++i) {
            float u = float(i) / float(segments), phi = u * kTwoPi;
            glm::vec3 n(std::sin(phi), 0.0f, std::cos(phi));
            prim.vertices.push_back(vertex(n * radius + glm::vec3(0, row ? -halfHeight : halfHeight, 0), n, {u, float(row)}));
        }
    gridIndices(prim, 0, segments, 1);
    for (int cap = 0; cap <= 1; ++cap) {
        float y = cap ? -halfHeight : halfHeight, sign = cap ? -1.0f : 1.0f;
        uint32_t center = uint32_t(prim.vertices.size());
        prim.vertices.push_back(vertex({0, y, 0}, {0, sign, 0}, {0.5f, 0.5f}));
        for (uint32_t i = 0; i <= segments; ++i) {
            float phi = float(i) / float(segments) * kTwoPi;
            glm::vec3 d(std::sin(phi), 0.0f, std::cos(phi));
            prim.vertices.push_back(vertex(d * radius + glm::vec3(0, y, 0), {0, sign, 0},
                                           {0.5f + 0.5f * d.x, 0.5f + 0.5f * d.z * sign}));
        }
        for (uint32_t i = 0; i < segments; ++i) {
            uint32_t a = center + 1 + i, b = a + 1;
            // Counter-clockwise seen from outside: the top cap seen from +y, the bottom from -y.
            if (cap)
                prim.indices.insert(prim.indices.end(), {center, b, a});
            else
                prim.indices.insert(prim.indices.end(), {center, a, b});
        }
    }
    return finish(std::move(prim));
}

Primitive makePlane(float size, float uvRepeat) {
    Primitive prim;
    float h = size * 0.5f;
    for (int r = 0; r <= 1; ++r)
        for (int c = 0; c <= 1; ++c)
            prim.vertices.push_back(vertex({c ? h : -h, 0.0f, r ? h : -h}, {0, 1, 0}, {c * uvRepeat, r * uvRepeat}));
    gridIndices(prim, 0, 1, 1);
    return finish(std::move(prim));
}

}  // namespace facet::render
