// The built-in procedural scene: counts, determinism, vertex attributes, bounds, camera framing, lighting.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>

#include "SceneChecks.h"
#include "facet/render/BuiltInScene.h"

namespace facet::render {
namespace {

size_t countLights(const Scene& scene, Light::Type type) {
    size_t n = 0;
    for (const Light& l : scene.lights) n += l.type == type ? 1 : 0;
    return n;
}

TEST(BuiltInScene, CountsOfDrawsLightsAndCamera) {
    for (uint32_t count : {0u, 1u, 7u, 64u, 100u, 1000u}) {
        Scene scene = builtInScene({count, 1});
        EXPECT_EQ(scene.draws.size(), size_t(count) + 1) << count;  // + the ground
        EXPECT_EQ(countLights(scene, Light::Type::Directional), 1u);
        EXPECT_EQ(countLights(scene, Light::Type::Point), 4u);
        EXPECT_EQ(countLights(scene, Light::Type::Spot), 2u);
        EXPECT_EQ(countLights(scene, Light::Type::Quad), 1u);
        EXPECT_EQ(countLights(scene, Light::Type::Ambient), 1u);
        EXPECT_EQ(scene.cameras.size(), 1u);
        expectSceneConsistent(scene);
    }
}

TEST(BuiltInScene, SharesMeshesBetweenObjects) {
    Scene scene = builtInScene({10000, 1});
    EXPECT_EQ(scene.draws.size(), 10001u);
    // 4 shapes x 13 object materials + the ground, however many objects there are.
    EXPECT_LE(scene.primitives.size(), 53u);
    EXPECT_GT(scene.triangleCount(), 10000u * 100u);
}

TEST(BuiltInScene, UsesEveryMaterialKindAndSeveralStandardFeatureMixes) {
    Scene scene = builtInScene({64, 1});
    std::set<MaterialKind> kinds;
    std::set<uint32_t> standardFeatures;
    std::set<int32_t> usedMaterials;
    for (const DrawItem& d : scene.draws) usedMaterials.insert(scene.primitives[d.primitive].material);
    for (int32_t m : usedMaterials) {
        kinds.insert(scene.materials[m].kind);
        if (scene.materials[m].kind == MaterialKind::Standard) standardFeatures.insert(scene.materials[m].features());
    }
    EXPECT_EQ(kinds.size(), 4u);
    EXPECT_GE(standardFeatures.size(), 5u);
    EXPECT_TRUE(standardFeatures.count(31));
    EXPECT_TRUE(standardFeatures.count(0));
    for (const ImageData& image : scene.images) {
        EXPECT_LE(image.width, 128u);
        EXPECT_EQ(image.rgba8.size(), size_t(image.width) * image.height * 4);
    }
}

TEST(BuiltInScene, IsDeterministicAndSeedDependent) {
    Scene a = builtInScene({200, 7}), b = builtInScene({200, 7}), c = builtInScene({200, 8});
    ASSERT_EQ(a.draws.size(), b.draws.size());
    for (size_t i = 0; i < a.draws.size(); ++i) {
        EXPECT_EQ(a.draws[i].primitive, b.draws[i].primitive);
        EXPECT_EQ(std::memcmp(&a.draws[i].world, &b.draws[i].world, sizeof(glm::mat4)), 0);
    }
    ASSERT_EQ(a.primitives.size(), b.primitives.size());
    for (size_t i = 0; i < a.primitives.size(); ++i) {
        ASSERT_EQ(a.primitives[i].vertices.size(), b.primitives[i].vertices.size());
        EXPECT_EQ(std::memcmp(a.primitives[i].vertices.data(), b.primitives[i].vertices.data(),
                              a.primitives[i].vertices.size() * sizeof(Vertex)), 0);
    }
    bool differs = false;
    for (size_t i = 1; i < a.draws.size(); ++i)
        differs |= std::memcmp(&a.draws[i].world, &c.draws[i].world, sizeof(glm::mat4)) != 0;
    EXPECT_TRUE(differs) << "the seed changes nothing";
}

TEST(BuiltInScene, TangentsAreUnitAndOrthogonalToNormals) {
    Scene scene = builtInScene({16, 1});
    for (const Primitive& p : scene.primitives) expectVerticesOrthonormal(p);
}

// Back-face culling needs counter-clockwise front faces: every triangle's geometric normal must agree with
// the (analytic) vertex normals of the procedural meshes.
TEST(BuiltInScene, TrianglesAreCounterClockwiseSeenFromOutside) {
    Scene scene = builtInScene({16, 1});
    for (size_t m = 0; m < scene.primitives.size(); ++m) {
        const Primitive& p = scene.primitives[m];
        for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
            const Vertex &a = p.vertices[p.indices[t]], &b = p.vertices[p.indices[t + 1]], &c = p.vertices[p.indices[t + 2]];
            glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
            if (glm::length(face) < 1e-6f) continue;  // the sphere's pole triangles are (nearly) degenerate
            ASSERT_GT(glm::dot(face, a.normal + b.normal + c.normal), 0.0f) << "primitive " << m << " triangle " << t / 3;
        }
    }
}

TEST(BuiltInScene, BoundsContainEveryDrawAndTheGround) {
    Scene scene = builtInScene({100, 3});
    EXPECT_LT(scene.boundsMin.x, -5.0f);
    EXPECT_GT(scene.boundsMax.x, 5.0f);
    EXPECT_NEAR(scene.boundsMin.y, 0.0f, 1e-4f);  // the ground plane is the lowest thing
    EXPECT_GT(scene.boundsMax.y, 0.5f);
    EXPECT_LT(scene.boundsMax.y, 2.0f);
    expectBoundsContainDraws(scene);
}

TEST(BuiltInScene, CameraSeesEveryObjectAtAnyCount) {
    for (uint32_t count : {1u, 100u, 1000u, 10000u}) {
        Scene scene = builtInScene({count, 1});
        const Camera& cam = scene.cameras[0];
        glm::mat4 viewProj = cam.projection(16.0f / 9.0f) * cam.view;
        for (size_t i = 1; i < scene.draws.size(); ++i) {
            glm::vec4 clip = viewProj * scene.draws[i].world * glm::vec4(0, 0, 0, 1);
            ASSERT_GT(clip.w, 0.0f);
            glm::vec3 ndc = glm::vec3(clip) / clip.w;
            ASSERT_LE(std::abs(ndc.x), 1.0f) << "object " << i << " of " << count;
            ASSERT_LE(std::abs(ndc.y), 1.0f) << "object " << i << " of " << count;
            ASSERT_GE(ndc.z, 0.0f);
            ASSERT_LE(ndc.z, 1.0f);
        }
    }
}

// A CPU estimate of what the renderer shows: a white Lambertian point on top of the ground at the center,
// tone mapped like encodeOutput at exposure 1. Neither black nor white.
TEST(BuiltInScene, LightingIsBalanced) {
    Scene scene = builtInScene({64, 1});
    glm::vec3 p(0.3f, 0.0f, 0.3f), n(0, 1, 0), albedo(0.8f), radiance(0.0f);
    for (const Light& l : scene.lights) {
        switch (l.type) {
        case Light::Type::Directional:
            radiance += albedo / 3.14159f * l.color * l.intensity * std::max(glm::dot(n, -l.direction), 0.0f);
            break;
        case Light::Type::Point:
        case Light::Type::Spot: {
            glm::vec3 toLight = l.position - p;
            float d2 = glm::dot(toLight, toLight);
            glm::vec3 wi = toLight / std::sqrt(d2);
            float window = l.range > 0.0f ? std::pow(std::clamp(1.0f - std::pow(std::sqrt(d2) / l.range, 4.0f), 0.0f, 1.0f), 2.0f) : 1.0f;
            float cone = 1.0f;
            if (l.type == Light::Type::Spot) {
                float t = std::clamp((glm::dot(-wi, l.direction) - std::cos(l.outerConeAngle)) /
                                     std::max(std::cos(l.innerConeAngle) - std::cos(l.outerConeAngle), 1e-4f), 0.0f, 1.0f);
                cone = t * t;
            }
            radiance += albedo / 3.14159f * l.color * l.intensity / d2 * window * cone * std::max(glm::dot(n, wi), 0.0f);
            break;
        }
        case Light::Type::Ambient: radiance += albedo * l.color; break;
        case Light::Type::Quad: {
            glm::vec3 c = (l.corners[0] + l.corners[2]) * 0.5f, toLight = c - p;
            float area = glm::length(glm::cross(l.corners[1] - l.corners[0], l.corners[3] - l.corners[0]));
            float d2 = glm::dot(toLight, toLight);
            glm::vec3 wi = toLight / std::sqrt(d2);
            radiance += albedo / 3.14159f * l.color * l.intensity * area / d2 * std::max(glm::dot(n, wi), 0.0f);
            break;
        }
        }
    }
    float luminance = 0.2126f * radiance.r + 0.7152f * radiance.g + 0.0722f * radiance.b;
    float toneMapped = std::pow(1.0f - std::exp(-luminance), 1.0f / 2.2f);
    std::printf("built-in scene: ground luminance %.3f, tone mapped %.3f\n", luminance, toneMapped);
    EXPECT_GT(toneMapped, 0.35f) << "radiance " << luminance;
    EXPECT_LT(toneMapped, 0.92f) << "radiance " << luminance;
}

}  // namespace
}  // namespace facet::render
