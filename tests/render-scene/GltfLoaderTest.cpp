// Real third-party glTF files (assimp-testmodels): geometry, textures, materials, cameras, node transforms.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <cmath>
#include <functional>
#include <map>

#include <nlohmann/json.hpp>

#include "Corruption.h"
#include "SceneChecks.h"
#include "TestFiles.h"
#include "facet/render/GltfLoader.h"

namespace facet::render {
namespace {

Scene loadOk(const std::string& relative) {
    auto scene = loadGltfScene(assimpModel(relative));
    EXPECT_TRUE(scene.ok()) << scene.message();
    if (!scene.ok()) return Scene{};
    expectSceneConsistent(*scene);
    for (const Primitive& p : scene->primitives) expectVerticesOrthonormal(p);
    return std::move(scene).value();
}

bool hasWarning(const Scene& scene, const std::string& text) {
    for (const std::string& w : scene.warnings)
        if (w.find(text) != std::string::npos) return true;
    return false;
}

TEST(GltfLoader, BoxTexturedIsTheSameInGltfGlbAndEmbedded) {
    Scene gltf = loadOk("BoxTextured-glTF/BoxTextured.gltf");
    Scene glb = loadOk("BoxTextured-glTF-Binary/BoxTextured.glb");
    Scene embedded = loadOk("BoxTextured-glTF-Embedded/BoxTextured.gltf");
    ASSERT_EQ(gltf.primitives.size(), 1u);
    EXPECT_EQ(gltf.primitives[0].vertices.size(), 24u);
    EXPECT_EQ(gltf.primitives[0].indices.size(), 36u);
    EXPECT_EQ(gltf.triangleCount(), 12u);
    ASSERT_EQ(gltf.images.size(), 1u);
    EXPECT_EQ(gltf.images[0].width, 211u);
    EXPECT_EQ(gltf.images[0].height, 211u);
    EXPECT_TRUE(gltf.images[0].srgb);
    const Material& m = gltf.materials[gltf.primitives[0].material];
    EXPECT_EQ(m.kind, MaterialKind::Standard);
    EXPECT_EQ(m.features(), kFeatureBaseColorTexture);
    EXPECT_TRUE(m.sampler.linear);
    EXPECT_TRUE(m.sampler.mipmaps);  // minFilter LINEAR_MIPMAP_LINEAR
    // The node's matrix turns the box (y up to z up): bounds are the unit cube either way.
    EXPECT_NEAR(gltf.boundsMin.x, -0.5f, 1e-5f);
    EXPECT_NEAR(gltf.boundsMax.y, 0.5f, 1e-5f);
    for (const Scene* other : {&glb, &embedded}) {
        ASSERT_EQ(other->primitives.size(), 1u);
        ASSERT_EQ(other->primitives[0].vertices.size(), gltf.primitives[0].vertices.size());
        EXPECT_EQ(std::memcmp(other->primitives[0].vertices.data(), gltf.primitives[0].vertices.data(),
                              gltf.primitives[0].vertices.size() * sizeof(Vertex)), 0);
        EXPECT_EQ(other->primitives[0].indices, gltf.primitives[0].indices);
        ASSERT_EQ(other->images.size(), 1u);
        EXPECT_EQ(other->images[0].rgba8, gltf.images[0].rgba8);
        ASSERT_EQ(other->draws.size(), 1u);
        EXPECT_EQ(std::memcmp(&other->draws[0].world, &gltf.draws[0].world, sizeof(glm::mat4)), 0);
    }
}

// Reads the GLB's JSON chunk directly and counts draws and triangles by walking the scene's node trees.
void countFromJson(const std::string& path, size_t& draws, size_t& triangles) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GE(bytes.size(), 20u);
    uint32_t jsonLength;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    nlohmann::json root = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
    draws = triangles = 0;
    std::function<void(int)> walk = [&](int node) {
        const auto& n = root["nodes"][node];
        if (n.contains("mesh"))
            for (const auto& prim : root["meshes"][n["mesh"].get<int>()]["primitives"]) {
                ASSERT_EQ(prim.value("mode", 4), 4);
                ++draws;
                triangles += root["accessors"][prim["indices"].get<int>()]["count"].get<size_t>() / 3;
            }
        for (const auto& c : n.value("children", nlohmann::json::array())) walk(c.get<int>());
    };
    for (const auto& root0 : root["scenes"][root.value("scene", 0)]["nodes"]) walk(root0.get<int>());
}

TEST(GltfLoader, TwoCylinderEngineCountsMatchTheJson) {
    std::string path = assimpModel("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    size_t draws = 0, triangles = 0;
    countFromJson(path, draws, triangles);
    Scene scene = loadOk("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    EXPECT_EQ(scene.draws.size(), draws);
    EXPECT_EQ(scene.triangleCount(), triangles);
    EXPECT_GT(triangles, 100000u);
    EXPECT_GT(scene.primitives.size(), 20u);
    expectBoundsContainDraws(scene);
    EXPECT_GT(glm::length(scene.boundsMax - scene.boundsMin), 100.0f);  // millimetres: a big model
}

TEST(GltfLoader, ClearCoatLoadsWithItsExtensionIgnored) {
    Scene scene = loadOk("ClearCoat-glTF/ClearCoatTest.gltf");
    EXPECT_EQ(scene.materials.size(), 19u + 0u);
    EXPECT_TRUE(hasWarning(scene, "KHR_materials_clearcoat")) << "no warning about the ignored extension";
    EXPECT_FALSE(scene.images.empty());
    bool normalMapped = false;
    for (const Material& m : scene.materials) normalMapped |= (m.features() & kFeatureNormalTexture) != 0;
    EXPECT_TRUE(normalMapped);
    for (const ImageData& image : scene.images)
        if (image.name.find("normal") != std::string::npos || image.name.find("Normal") != std::string::npos) {
            EXPECT_FALSE(image.srgb) << image.name;
        }
}

// The file's one BLEND material (its coating layer) keeps its mode; the rest are OPAQUE with glTF's cutoff.
TEST(GltfLoader, AlphaModesAreLoaded) {
    Scene scene = loadOk("ClearCoat-glTF/ClearCoatTest.gltf");
    size_t blended = 0;
    for (const Material& m : scene.materials) {
        EXPECT_FLOAT_EQ(m.alphaCutoff, 0.5f) << m.name;
        if (m.alphaMode == Material::AlphaMode::Blend) {
            ++blended;
            EXPECT_EQ(m.name, "Partial_Coating");
            EXPECT_NE(m.features() & kFeatureAlphaBlend, 0u);
            EXPECT_EQ(m.features() & kFeatureAlphaMask, 0u);
        } else {
            EXPECT_EQ(m.alphaMode, Material::AlphaMode::Opaque) << m.name;
            EXPECT_EQ(m.features() & (kFeatureAlphaBlend | kFeatureAlphaMask), 0u) << m.name;
        }
    }
    EXPECT_EQ(blended, 1u);
    EXPECT_FALSE(hasWarning(scene, "alphaMode"));
}

// KHR_texture_transform: offset, rotation and scale become the material's uv transform rows (the file's
// materials are named after what they test), and the feature bit is set only where it is not the identity.
TEST(GltfLoader, TextureTransformsAreLoaded) {
    Scene scene = loadOk("textureTransform/TextureTransformTest.gltf");
    EXPECT_FALSE(hasWarning(scene, "KHR_texture_transform")) << "the extension is applied, not ignored";
    std::map<std::string, const Material*> byName;
    for (const Material& m : scene.materials) byName[m.name] = &m;
    auto rows = [&](const char* name) {
        EXPECT_TRUE(byName.count(name)) << name;
        return byName.count(name) ? byName[name]->uvTransform : std::array<glm::vec3, 2>{};
    };
    auto near = [](const glm::vec3& a, const glm::vec3& b) { return glm::all(glm::lessThan(glm::abs(a - b), glm::vec3(1e-5f))); };
    EXPECT_TRUE(near(rows("Offset U")[0], {1, 0, 0.5f}) && near(rows("Offset U")[1], {0, 1, 0}));
    EXPECT_TRUE(near(rows("Offset V")[0], {1, 0, 0}) && near(rows("Offset V")[1], {0, 1, 0.5f}));
    const float c = std::cos(0.39269908f), s = std::sin(0.39269908f);
    EXPECT_TRUE(near(rows("Rotation")[0], {c, s, 0}) && near(rows("Rotation")[1], {-s, c, 0}));
    EXPECT_TRUE(near(rows("Scale")[0], {1.5f, 0, 0}) && near(rows("Scale")[1], {0, 1.5f, 0}));
    size_t transformed = 0;
    for (const Material& m : scene.materials) transformed += (m.features() & kFeatureUvTransform) != 0;
    EXPECT_GE(transformed, 5u);
    EXPECT_LT(transformed, scene.materials.size()) << "the untransformed materials must not get the bit";
}

TEST(GltfLoader, CamerasArePerspectiveAndOrthographic) {
    Scene scene = loadOk("cameras/Cameras.gltf");
    ASSERT_EQ(scene.cameras.size(), 2u);
    const Camera& persp = scene.cameras[0];
    const Camera& ortho = scene.cameras[1];
    EXPECT_TRUE(persp.perspective);
    EXPECT_FLOAT_EQ(persp.yfov, 0.7f);
    EXPECT_FLOAT_EQ(persp.aspectRatio, 1.0f);
    EXPECT_FLOAT_EQ(persp.znear, 0.01f);
    EXPECT_FLOAT_EQ(persp.zfar, 100.0f);
    EXPECT_FALSE(ortho.perspective);
    EXPECT_FLOAT_EQ(ortho.xmag, 1.0f);
    EXPECT_NEAR(glm::length(persp.position - glm::vec3(0.5f, 0.5f, 3.0f)), 0.0f, 1e-6f);
    // The camera looks down its -Z: the world origin region (z < 3) is in front, so view-space z < 0.
    glm::vec4 origin = persp.view * glm::vec4(0.5f, 0.5f, 0.0f, 1.0f);
    EXPECT_NEAR(origin.z, -3.0f, 1e-5f);
    // Depth 0..1 at near and far (RH_ZO).
    glm::mat4 proj = persp.projection(2.0f);
    glm::vec4 nearPoint = proj * glm::vec4(0, 0, -0.01f, 1), farPoint = proj * glm::vec4(0, 0, -100.0f, 1);
    EXPECT_NEAR(nearPoint.z / nearPoint.w, 0.0f, 1e-5f);
    EXPECT_NEAR(farPoint.z / farPoint.w, 1.0f, 1e-5f);
    EXPECT_NEAR(proj[0][0] * 1.0f, proj[1][1], 1e-6f);  // aspectRatio 1 from the file, not the viewport's 2
}

TEST(GltfLoader, InfiniteFarPlaneKeepsDepthInRange) {
    Camera cam;
    cam.zfar = 0.0f;
    cam.znear = 0.1f;
    glm::mat4 proj = cam.projection(1.5f);
    for (float z : {-0.1f, -1.0f, -1000.0f, -1e6f}) {
        glm::vec4 p = proj * glm::vec4(0, 0, z, 1);
        EXPECT_GE(p.z / p.w, -1e-6f);
        EXPECT_LE(p.z / p.w, 1.0f);
    }
    glm::vec4 nearPoint = proj * glm::vec4(0, 0, -0.1f, 1);
    EXPECT_NEAR(nearPoint.z / nearPoint.w, 0.0f, 1e-6f);
}

TEST(GltfLoader, FilesWithoutRootSceneLoad) {
    for (const char* file : {"TestNoRootNode/NoScene.gltf", "TestNoRootNode/SceneWithoutNodes.gltf"}) {
        auto scene = loadGltfScene(assimpModel(file));
        EXPECT_TRUE(scene.ok()) << scene.message();
    }
}

TEST(GltfLoader, PrimitiveModesBecomeTriangleListsOrAreSkipped) {
    // Mesh_PrimitiveMode_00..15 (glTF-Asset-Generator): points, lines, loops, strips, triangles, strips, fans.
    size_t triangleFiles = 0;
    for (int i = 0; i <= 15; ++i) {
        char name[96];
        std::snprintf(name, sizeof name, "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_%02d.gltf", i);
        auto scene = loadGltfScene(assimpModel(name));
        ASSERT_TRUE(scene.ok()) << scene.message();
        expectSceneConsistent(*scene);
        if (!scene->draws.empty()) {
            ++triangleFiles;
            EXPECT_EQ(scene->triangleCount(), 2u) << name;  // every file draws one quad
            // Strips and fans keep the winding: every triangle is counter-clockwise seen from +z, where the
            // generator's quads face (the files have no normals, so flat normals would agree with any winding).
            const Primitive& p = scene->primitives[scene->draws[0].primitive];
            for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
                const Vertex &a = p.vertices[p.indices[t]], &b = p.vertices[p.indices[t + 1]], &c = p.vertices[p.indices[t + 2]];
                glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
                EXPECT_GT(face.z, 0.0f) << name << " triangle " << t / 3;
                EXPECT_GT(a.normal.z, 0.99f) << name;
            }
        } else {
            EXPECT_TRUE(hasWarning(*scene, "skipped")) << name;
        }
    }
    EXPECT_GE(triangleFiles, 6u);
}

TEST(GltfLoader, DefaultLightsAndCameraFrameTheBounds) {
    Scene scene = loadOk("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    ASSERT_TRUE(scene.lights.empty());
    addDefaultLights(scene);
    ASSERT_EQ(scene.lights.size(), 3u);
    EXPECT_EQ(scene.lights[0].type, Light::Type::Directional);
    EXPECT_EQ(scene.lights[1].type, Light::Type::Ambient);
    EXPECT_EQ(scene.lights[2].type, Light::Type::Point);
    Camera cam = defaultCamera(scene);
    glm::mat4 viewProj = cam.projection(1.0f) * cam.view;
    for (int corner = 0; corner < 8; ++corner) {
        glm::vec3 p((corner & 1) ? scene.boundsMax.x : scene.boundsMin.x, (corner & 2) ? scene.boundsMax.y : scene.boundsMin.y,
                    (corner & 4) ? scene.boundsMax.z : scene.boundsMin.z);
        glm::vec4 clip = viewProj * glm::vec4(p, 1.0f);
        ASSERT_GT(clip.w, 0.0f);
        EXPECT_LE(std::abs(clip.x / clip.w), 1.0f);
        EXPECT_LE(std::abs(clip.y / clip.w), 1.0f);
        EXPECT_GE(clip.z / clip.w, 0.0f);
        EXPECT_LE(clip.z / clip.w, 1.0f);
    }
}

// No sample file has KHR_lights_punctual lights, so the test adds some to the embedded box: a directional
// light turned by a parent node, a point light translated, a spot light with cones.
TEST(GltfLoader, PunctualLightsArePlacedByTheirNodes) {
    nlohmann::json box = embeddedBox();
    box["extensionsUsed"] = {"KHR_lights_punctual"};
    box["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "directional"}, {"color", {1.0, 0.5, 0.25}}, {"intensity", 3.0}},
        {{"type", "point"}, {"intensity", 20.0}, {"range", 8.0}},
        {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.5}}}}};
    size_t first = box["nodes"].size();
    // Node first: rotated -90 degrees about x, so its -Z points down (-Y); its child carries the sun.
    box["nodes"].push_back({{"rotation", {-0.70710678, 0.0, 0.0, 0.70710678}}, {"children", {first + 1}}});
    box["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    box["nodes"].push_back({{"translation", {1.0, 2.0, 3.0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 1}}}}}});
    box["nodes"].push_back({{"translation", {0.0, 5.0, 0.0}}, {"rotation", {-0.70710678, 0.0, 0.0, 0.70710678}},
                            {"extensions", {{"KHR_lights_punctual", {{"light", 2}}}}}});
    for (size_t n : {first, first + 2, first + 3}) box["scenes"][0]["nodes"].push_back(n);
    auto scene = loadGltfScene(writeScratchJson("lights.gltf", box));
    ASSERT_TRUE(scene.ok()) << scene.message();
    ASSERT_EQ(scene->lights.size(), 3u);
    const Light &sun = scene->lights[0], &point = scene->lights[1], &spot = scene->lights[2];
    EXPECT_EQ(sun.type, Light::Type::Directional);
    EXPECT_NEAR(glm::length(sun.direction - glm::vec3(0, -1, 0)), 0.0f, 1e-5f);
    EXPECT_FLOAT_EQ(sun.intensity, 3.0f);
    EXPECT_FLOAT_EQ(sun.color.g, 0.5f);
    EXPECT_EQ(point.type, Light::Type::Point);
    EXPECT_NEAR(glm::length(point.position - glm::vec3(1, 2, 3)), 0.0f, 1e-6f);
    EXPECT_FLOAT_EQ(point.range, 8.0f);
    EXPECT_FLOAT_EQ(point.color.b, 1.0f);  // default white
    EXPECT_EQ(spot.type, Light::Type::Spot);
    EXPECT_NEAR(glm::length(spot.position - glm::vec3(0, 5, 0)), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(spot.direction - glm::vec3(0, -1, 0)), 0.0f, 1e-5f);
    EXPECT_FLOAT_EQ(spot.innerConeAngle, 0.2f);
    EXPECT_FLOAT_EQ(spot.outerConeAngle, 0.5f);
    box["nodes"][first + 1]["extensions"]["KHR_lights_punctual"]["light"] = 9;
    auto bad = loadGltfScene(writeScratchJson("lights-bad.gltf", box));
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.message().find("light 9 does not exist"), std::string::npos) << bad.message();
}

TEST(GltfLoader, EmissiveStrengthScalesTheEmissiveFactor) {
    nlohmann::json box = embeddedBox();
    box["extensionsUsed"] = {"KHR_materials_emissive_strength"};
    box["extensionsRequired"] = {"KHR_materials_emissive_strength"};
    box["materials"][0]["emissiveFactor"] = {1.0, 0.5, 0.0};
    box["materials"][0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] = 4.0;
    auto scene = loadGltfScene(writeScratchJson("emissive-strength.gltf", box));
    ASSERT_TRUE(scene.ok()) << scene.message();
    EXPECT_FLOAT_EQ(scene->materials[0].emissiveFactor.x, 4.0f);
    EXPECT_FLOAT_EQ(scene->materials[0].emissiveFactor.y, 2.0f);
    EXPECT_EQ(scene->materials[0].features(), kFeatureBaseColorTexture | kFeatureEmissive);
    EXPECT_TRUE(scene->warnings.empty()) << scene->warnings.front();
}

TEST(GltfLoader, NodeTransformsCompose) {
    nlohmann::json box = embeddedBox();
    // Replace the root matrix by TRS: translate (10, 0, 0), scale 2; the child keeps its identity.
    box["nodes"][0].erase("matrix");
    box["nodes"][0]["translation"] = {10.0, 0.0, 0.0};
    box["nodes"][0]["scale"] = {2.0, 2.0, 2.0};
    auto scene = loadGltfScene(writeScratchJson("trs.gltf", box));
    ASSERT_TRUE(scene.ok()) << scene.message();
    EXPECT_NEAR(scene->boundsMin.x, 9.0f, 1e-5f);   // the unit box, doubled, around x = 10
    EXPECT_NEAR(scene->boundsMax.x, 11.0f, 1e-5f);
    EXPECT_NEAR(scene->boundsMax.y, 1.0f, 1e-5f);
    glm::mat4 n = scene->draws[0].normalMatrix;
    EXPECT_NEAR(n[0][0], 0.5f, 1e-6f);  // inverse transpose of a uniform scale 2
}

TEST(GltfLoader, MissingNormalsAndUvsAreCompleted) {
    nlohmann::json box = embeddedBox();
    box["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
    auto flat = loadGltfScene(writeScratchJson("no-normals.gltf", box));
    ASSERT_TRUE(flat.ok()) << flat.message();
    const Primitive& p = flat->primitives[0];
    EXPECT_EQ(p.vertices.size(), 36u);  // flat shading unshares the vertices
    expectVerticesOrthonormal(p);
    for (size_t t = 0; t < p.indices.size(); t += 3) {
        const Vertex &a = p.vertices[p.indices[t]], &b = p.vertices[p.indices[t + 1]], &c = p.vertices[p.indices[t + 2]];
        glm::vec3 face = glm::normalize(glm::cross(b.position - a.position, c.position - a.position));
        EXPECT_NEAR(glm::dot(face, a.normal), 1.0f, 1e-5f);
    }
    box = embeddedBox();
    box["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_0");
    auto noUv = loadGltfScene(writeScratchJson("no-uvs.gltf", box));
    ASSERT_TRUE(noUv.ok()) << noUv.message();
    expectVerticesOrthonormal(noUv->primitives[0]);  // degenerate uvs: the orthogonal fallback
    box = embeddedBox();
    box["meshes"][0]["primitives"][0].erase("material");
    auto noMaterial = loadGltfScene(writeScratchJson("no-material.gltf", box));
    ASSERT_TRUE(noMaterial.ok()) << noMaterial.message();
    ASSERT_EQ(noMaterial->materials.size(), 2u);  // the file's, unused, and the appended default
    EXPECT_EQ(noMaterial->primitives[0].material, 1);
    EXPECT_EQ(noMaterial->materials[1].name, "default");
}

TEST(GltfLoader, TangentsFollowTheUvDirection) {
    Scene scene = loadOk("BoxTextured-glTF/BoxTextured.gltf");
    const Primitive& p = scene.primitives[0];
    // For each triangle, moving along +u must move along the tangent: dP/du . T > 0.
    for (size_t t = 0; t < p.indices.size(); t += 3) {
        const Vertex &a = p.vertices[p.indices[t]], &b = p.vertices[p.indices[t + 1]], &c = p.vertices[p.indices[t + 2]];
        glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
        glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
        float det = d1.x * d2.y - d2.x * d1.y;
        ASSERT_NE(det, 0.0f);
        glm::vec3 dPdu = (e1 * d2.y - e2 * d1.y) / det;
        EXPECT_GT(glm::dot(dPdu, glm::vec3(a.tangent)), 0.0f) << "triangle " << t / 3;
    }
}

}  // namespace
}  // namespace facet::render
