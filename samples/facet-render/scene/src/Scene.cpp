// The Scene model's few computed members.
#include "facet/render/Scene.h"

#include <algorithm>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace facet::render {

uint32_t Material::features() const {
    uint32_t bits = 0;
    if (baseColorTexture >= 0) bits |= kFeatureBaseColorTexture;
    if (metallicRoughnessTexture >= 0) bits |= kFeatureMetallicRoughnessTexture;
    if (normalTexture >= 0) bits |= kFeatureNormalTexture;
    if (occlusionTexture >= 0) bits |= kFeatureOcclusionTexture;
    if (emissiveTexture >= 0 || emissiveFactor != glm::vec3(0.0f)) bits |= kFeatureEmissive;
    if (alphaMode == AlphaMode::Mask) bits |= kFeatureAlphaMask;
    if (alphaMode == AlphaMode::Blend) bits |= kFeatureAlphaBlend;
    if (uvTransform[0] != glm::vec3(1, 0, 0) || uvTransform[1] != glm::vec3(0, 1, 0)) bits |= kFeatureUvTransform;
    return bits;
}

glm::mat4 Camera::projection(float viewportAspect) const {
    float aspect = aspectRatio > 0.0f ? aspectRatio : viewportAspect;
    if (!(aspect > 0.0f)) aspect = 1.0f;  // a zero-sized viewport must not produce NaNs
    float nearPlane = znear > 0.0f ? znear : 0.01f;
    if (!perspective) {
        float farPlane = zfar > nearPlane ? zfar : nearPlane + 1000.0f;
        return glm::orthoRH_ZO(-xmag, xmag, -ymag, ymag, nearPlane, farPlane);
    }
    float fov = yfov > 0.0f ? yfov : 0.8f;
    if (zfar > nearPlane) return glm::perspectiveRH_ZO(fov, aspect, nearPlane, zfar);
    // Infinite far plane, depth 0..1: the limit of perspectiveRH_ZO as far -> infinity.
    float f = 1.0f / std::tan(fov * 0.5f);
    glm::mat4 m(0.0f);
    m[0][0] = f / aspect;
    m[1][1] = f;
    m[2][2] = -1.0f;
    m[2][3] = -1.0f;
    m[3][2] = -nearPlane;
    return m;
}

size_t Scene::triangleCount() const {
    size_t count = 0;
    for (const DrawItem& draw : draws)
        if (draw.primitive < primitives.size()) count += primitives[draw.primitive].indices.size() / 3;
    return count;
}

glm::mat4 normalMatrixOf(const glm::mat4& world) {
    glm::mat3 upper(world);
    float det = glm::determinant(upper);
    // A singular matrix (a zero scale) has no inverse; keep the upper 3x3 rather than produce infinities.
    glm::mat3 normal = std::abs(det) > 1e-20f ? glm::transpose(glm::inverse(upper)) : upper;
    return glm::mat4(normal);
}

void computeBounds(Scene& scene) {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    glm::vec3 lo(kInf), hi(-kInf);
    // Every vertex of every draw, not transformed boxes: boxes of rotated boxes overstate the bounds, and a
    // few million multiply-adds for the largest benchmark scene cost milliseconds.
    for (const DrawItem& draw : scene.draws) {
        if (draw.primitive >= scene.primitives.size()) continue;
        for (const Vertex& v : scene.primitives[draw.primitive].vertices) {
            glm::vec3 w = glm::vec3(draw.world * glm::vec4(v.position, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    }
    if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);  // nothing drawn
    scene.boundsMin = lo;
    scene.boundsMax = hi;
}

}  // namespace facet::render
