// Shared scene invariants (SceneChecks.h) and test-file locations (TestFiles.h).
#include "TestFiles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "SceneChecks.h"

namespace facet::render {

void expectSceneConsistent(const Scene& scene) {
    if (!scene.primitives.empty()) {
        EXPECT_FALSE(scene.materials.empty());
    }
    for (size_t i = 0; i < scene.primitives.size(); ++i) {
        const Primitive& p = scene.primitives[i];
        EXPECT_EQ(p.indices.size() % 3, 0u) << "primitive " << i;
        EXPECT_GE(p.material, 0) << "primitive " << i;
        EXPECT_LT(size_t(p.material), scene.materials.size()) << "primitive " << i;
        for (uint32_t index : p.indices) {
            ASSERT_LT(index, p.vertices.size()) << "primitive " << i;
        }
    }
    for (const DrawItem& d : scene.draws) ASSERT_LT(d.primitive, scene.primitives.size());
    for (const Material& m : scene.materials)
        for (int32_t t : {m.baseColorTexture, m.metallicRoughnessTexture, m.normalTexture, m.occlusionTexture,
                          m.emissiveTexture}) {
            EXPECT_GE(t, -1) << m.name;
            EXPECT_LT(t, int32_t(scene.images.size())) << m.name;
        }
    for (const ImageData& image : scene.images) {
        EXPECT_GT(image.width, 0u) << image.name;
        EXPECT_GT(image.height, 0u) << image.name;
        EXPECT_EQ(image.rgba8.size(), size_t(image.width) * image.height * 4) << image.name;
    }
}

void expectVerticesOrthonormal(const Primitive& primitive) {
    for (size_t i = 0; i < primitive.vertices.size(); ++i) {
        const Vertex& v = primitive.vertices[i];
        glm::vec3 t(v.tangent);
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f) << "vertex " << i;
        ASSERT_NEAR(glm::length(t), 1.0f, 1e-3f) << "vertex " << i;
        ASSERT_NEAR(glm::dot(v.normal, t), 0.0f, 1e-3f) << "vertex " << i;
        ASSERT_EQ(std::abs(v.tangent.w), 1.0f) << "vertex " << i;
        ASSERT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y)) << "vertex " << i;
    }
}

void expectBoundsContainDraws(const Scene& scene) {
    glm::vec3 slack = (scene.boundsMax - scene.boundsMin) * 1e-4f + glm::vec3(1e-4f);
    for (const DrawItem& d : scene.draws)
        for (const Vertex& v : scene.primitives[d.primitive].vertices) {
            glm::vec3 w(d.world * glm::vec4(v.position, 1.0f));
            ASSERT_TRUE(glm::all(glm::greaterThanEqual(w, scene.boundsMin - slack)));
            ASSERT_TRUE(glm::all(glm::lessThanEqual(w, scene.boundsMax + slack)));
        }
}

std::string assimpModel(const std::string& relative) {
    std::string path = std::string(kAssimpGltfDir) + "/" + relative;
    if (!std::filesystem::exists(kAssimpGltfDir))
        ADD_FAILURE() << kAssimpGltfDir << " is missing: run scripts/install-deps.sh (package assimp-testmodels)";
    else if (!std::filesystem::exists(path))
        ADD_FAILURE() << path << " is missing from assimp-testmodels";
    return path;
}

std::string scratchDir() {
    std::string dir = std::string(FACET_BUILD_DIR) + "/test-output/render-scene";
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace facet::render
