// The built-in procedural scene. Everything derives from the options through a counter-based hash, so the
// same options give the same scene on every machine (no std:: distributions, whose output is unspecified).
#include "facet/render/BuiltInScene.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "MeshGen.h"
#include "ProceduralTextures.h"

namespace facet::render {

namespace {

constexpr float kSpacing = 1.6f;      // grid pitch: objects are about 1 unit wide
constexpr uint32_t kTextureSize = 64;

// A uniform float in [0, 1) from (seed, object, channel): splitmix64 finalizer over the packed key.
float hash01(uint32_t seed, uint32_t object, uint32_t channel) {
    uint64_t z = (uint64_t(seed) << 40) ^ (uint64_t(object) << 8) ^ channel;
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return float(z >> 40) / float(1ull << 24);
}

Material makeMaterial(const char* name, MaterialKind kind, const glm::vec3& color, float metallic, float roughness) {
    Material m;
    m.name = name;
    m.kind = kind;
    m.baseColorFactor = glm::vec4(color, 1.0f);
    m.metallicFactor = metallic;
    m.roughnessFactor = roughness;
    return m;
}

struct Images {
    int32_t checker, objectChecker, normal, metallicRoughness, emissive, occlusion, cutout;
};

Images addImages(Scene& scene) {
    Images ids{};
    auto add = [&](ImageData image) {
        scene.images.push_back(std::move(image));
        return int32_t(scene.images.size() - 1);
    };
    ids.checker = add(makeCheckerTexture(kTextureSize, glm::vec3(0.75f), glm::vec3(0.35f)));
    ids.objectChecker = add(makeCheckerTexture(kTextureSize, glm::vec3(0.9f, 0.75f, 0.2f), glm::vec3(0.15f, 0.35f, 0.8f)));
    scene.images.back().name = "checker-colored";
    ids.normal = add(makeBumpNormalTexture(kTextureSize));
    ids.metallicRoughness = add(makeMetallicRoughnessTexture(kTextureSize));
    ids.emissive = add(makeEmissiveTexture(kTextureSize));
    ids.occlusion = add(makeOcclusionTexture(kTextureSize));
    ids.cutout = add(makeCutoutTexture(kTextureSize));
    return ids;
}

// Material 0 is the ground; the rest are assigned to objects in turn (every kind, several feature mixes).
void addMaterials(Scene& scene, const Images& img) {
    using K = MaterialKind;
    Material ground = makeMaterial("ground", K::TexturedLambertian, glm::vec3(0.9f), 0.0f, 1.0f);
    ground.baseColorTexture = img.checker;
    scene.materials.push_back(ground);

    scene.materials.push_back(makeMaterial("lambert-red", K::Lambertian, {0.7f, 0.12f, 0.1f}, 0.0f, 1.0f));
    scene.materials.push_back(makeMaterial("lambert-white", K::Lambertian, glm::vec3(0.8f), 0.0f, 1.0f));
    Material texturedLambert = makeMaterial("lambert-textured", K::TexturedLambertian, glm::vec3(1.0f), 0.0f, 1.0f);
    texturedLambert.baseColorTexture = img.objectChecker;
    scene.materials.push_back(texturedLambert);
    scene.materials.push_back(makeMaterial("glossy-gold", K::Glossy, {1.0f, 0.77f, 0.34f}, 1.0f, 0.3f));
    scene.materials.push_back(makeMaterial("glossy-blue-plastic", K::Glossy, {0.1f, 0.25f, 0.7f}, 0.0f, 0.35f));

    // Standard materials, one per feature mix: 0, 1, 1|4, 1|2, 16, 1|8, 31.
    scene.materials.push_back(makeMaterial("standard-plain", K::Standard, {0.2f, 0.7f, 0.3f}, 0.0f, 0.5f));
    Material baseColor = makeMaterial("standard-basecolor", K::Standard, glm::vec3(1.0f), 0.0f, 0.6f);
    baseColor.baseColorTexture = img.objectChecker;
    scene.materials.push_back(baseColor);
    Material normal = makeMaterial("standard-normal", K::Standard, {0.8f, 0.8f, 0.85f}, 0.0f, 0.4f);
    normal.baseColorTexture = img.checker;
    normal.normalTexture = img.normal;
    scene.materials.push_back(normal);
    Material mr = makeMaterial("standard-metallic-roughness", K::Standard, {0.95f, 0.6f, 0.5f}, 1.0f, 1.0f);
    mr.baseColorTexture = img.checker;
    mr.metallicRoughnessTexture = img.metallicRoughness;
    scene.materials.push_back(mr);
    Material emissive = makeMaterial("standard-emissive", K::Standard, glm::vec3(0.1f), 0.0f, 0.8f);
    emissive.emissiveFactor = glm::vec3(2.0f);
    emissive.emissiveTexture = img.emissive;
    scene.materials.push_back(emissive);
    Material occlusion = makeMaterial("standard-occlusion", K::Standard, glm::vec3(1.0f), 0.0f, 0.7f);
    occlusion.baseColorTexture = img.objectChecker;
    occlusion.occlusionTexture = img.occlusion;
    scene.materials.push_back(occlusion);
    Material full = makeMaterial("standard-full", K::Standard, glm::vec3(1.0f), 1.0f, 1.0f);
    full.baseColorTexture = img.objectChecker;
    full.metallicRoughnessTexture = img.metallicRoughness;
    full.normalTexture = img.normal;
    full.occlusionTexture = img.occlusion;
    full.emissiveTexture = img.emissive;
    full.emissiveFactor = glm::vec3(0.6f);
    full.normalScale = 0.8f;
    full.occlusionStrength = 0.9f;
    full.doubleSided = true;
    scene.materials.push_back(full);
    // Alpha-tested holes (glTF MASK), double sided so the inside shows through them.
    Material cutout = makeMaterial("standard-cutout", K::Standard, glm::vec3(1.0f), 0.0f, 0.6f);
    cutout.baseColorTexture = img.cutout;
    cutout.alphaMode = Material::AlphaMode::Mask;
    cutout.alphaCutoff = 0.5f;
    cutout.doubleSided = true;
    scene.materials.push_back(cutout);
}

Light pointLight(const glm::vec3& position, const glm::vec3& color, float intensity, float range) {
    Light l;
    l.type = Light::Type::Point;
    l.position = position;
    l.color = color;
    l.intensity = intensity;
    l.range = range;
    return l;
}

// Lights scale with the grid only where they must (the quad panel and the spots stay near the center, the
// point lights spread to the quadrants) so the center's exposure is the same at any object count.
void addLights(Scene& scene, float halfExtent) {
    Light sun;
    sun.type = Light::Type::Directional;
    sun.direction = glm::normalize(glm::vec3(-0.4f, -1.0f, -0.3f));
    sun.color = {1.0f, 0.95f, 0.85f};
    sun.intensity = 1.6f;
    scene.lights.push_back(sun);

    float q = std::max(halfExtent * 0.5f, 1.5f), range = std::max(8.0f, halfExtent);
    scene.lights.push_back(pointLight({-q, 2.2f, -q}, {1.0f, 0.5f, 0.3f}, 6.0f, range));
    scene.lights.push_back(pointLight({q, 2.2f, -q}, {0.3f, 0.6f, 1.0f}, 6.0f, range));
    scene.lights.push_back(pointLight({-q, 2.2f, q}, {0.4f, 1.0f, 0.4f}, 6.0f, range));
    scene.lights.push_back(pointLight({q, 2.2f, q}, {1.0f, 0.9f, 0.6f}, 6.0f, range));

    for (int s = 0; s < 2; ++s) {
        Light spot;
        spot.type = Light::Type::Spot;
        float side = s ? 1.0f : -1.0f;
        spot.position = {side * 3.0f, 4.0f, 3.0f};
        spot.direction = glm::normalize(glm::vec3(side * 1.5f, 0.0f, 1.5f) - spot.position);
        spot.color = s ? glm::vec3(1.0f, 0.85f, 0.7f) : glm::vec3(0.7f, 0.85f, 1.0f);
        spot.intensity = 15.0f;
        spot.range = 0.0f;
        spot.innerConeAngle = 0.25f;
        spot.outerConeAngle = 0.45f;
        scene.lights.push_back(spot);
    }

    // An emitter panel 3.5 units above the center, facing down: cross(c1 - c0, c3 - c0) = -y.
    Light quad;
    quad.type = Light::Type::Quad;
    quad.color = {1.0f, 0.97f, 0.9f};
    quad.intensity = 2.0f;
    quad.corners = {glm::vec3(-1.0f, 3.5f, -1.0f), glm::vec3(1.0f, 3.5f, -1.0f), glm::vec3(1.0f, 3.5f, 1.0f),
                    glm::vec3(-1.0f, 3.5f, 1.0f)};
    quad.position = glm::vec3(0.0f, 3.5f, 0.0f);
    quad.direction = glm::vec3(0.0f, -1.0f, 0.0f);
    scene.lights.push_back(quad);

    Light ambient;
    ambient.type = Light::Type::Ambient;
    ambient.color = {0.16f, 0.18f, 0.22f};
    ambient.intensity = 1.0f;
    scene.lights.push_back(ambient);
}

// A perspective camera above and in front of the grid that sees the grid's whole bounding sphere (the
// ground plane's margin may be cut off), so any object count stays in view.
Camera makeCamera(float halfExtent) {
    Camera cam;
    cam.name = "built-in";
    cam.perspective = true;
    cam.yfov = glm::radians(45.0f);
    glm::vec3 center(0.0f, 0.5f, 0.0f);
    float radius = std::max(halfExtent * 1.41421356f + 0.6f, 1.0f);
    float distance = radius / std::sin(cam.yfov * 0.5f);
    glm::vec3 dir = glm::normalize(glm::vec3(0.35f, 0.85f, 1.0f));
    cam.position = center + dir * distance;
    cam.view = glm::lookAt(cam.position, center, glm::vec3(0, 1, 0));
    cam.znear = std::max(0.05f, distance * 0.02f);
    cam.zfar = distance + radius * 3.0f;
    return cam;
}

}  // namespace

Scene builtInScene(const BuiltInSceneOptions& options) {
    Scene scene;
    scene.name = "built-in";
    Images img = addImages(scene);
    addMaterials(scene, img);

    uint32_t columns = std::max(1u, uint32_t(std::ceil(std::sqrt(double(options.objectCount)))));
    uint32_t rows = options.objectCount == 0 ? 0 : (options.objectCount + columns - 1) / columns;
    float halfExtent = float(columns) * kSpacing * 0.5f;
    float groundSize = (float(columns) + 1.0f) * kSpacing * 1.3f;

    Primitive ground = makePlane(groundSize, groundSize / 4.0f);
    ground.material = 0;
    scene.primitives.push_back(std::move(ground));
    // The shared object meshes: primitive 1 + kind; their material is set per object through a copy only
    // when it differs, so meshes are shared per (shape, material) pair rather than duplicated per object.
    struct Shape { Primitive mesh; float restHeight; };
    Shape shapes[4] = {{makeSphere(0.5f, 32, 16), 0.5f},
                       {makeBox(glm::vec3(0.4f)), 0.4f},
                       {makeTorus(0.35f, 0.15f, 32, 16), 0.46f},
                       {makeCylinder(0.4f, 0.45f, 32), 0.45f}};
    uint32_t objectMaterials = uint32_t(scene.materials.size() - 1);
    std::vector<int32_t> primitiveOf(4 * objectMaterials, -1);

    scene.draws.push_back({0, glm::mat4(1.0f), glm::mat4(1.0f)});
    for (uint32_t i = 0; i < options.objectCount; ++i) {
        uint32_t shape = (i + i / 4 + options.seed) % 4;
        // 7 is coprime with the object material count (13), so consecutive objects cycle through all of them.
        uint32_t material = 1 + (i * 7 + options.seed) % objectMaterials;
        int32_t& prim = primitiveOf[shape * objectMaterials + material - 1];
        if (prim < 0) {
            Primitive p = shapes[shape].mesh;
            p.material = int32_t(material);
            scene.primitives.push_back(std::move(p));
            prim = int32_t(scene.primitives.size() - 1);
        }
        uint32_t col = i % columns, row = i / columns;
        float x = (float(col) - float(columns - 1) * 0.5f) * kSpacing + (hash01(options.seed, i, 0) - 0.5f) * 0.3f;
        float z = (float(row) - float(rows - 1) * 0.5f) * kSpacing + (hash01(options.seed, i, 1) - 0.5f) * 0.3f;
        float scale = 0.8f + 0.3f * hash01(options.seed, i, 2);
        float yaw = hash01(options.seed, i, 3) * 6.2831853f;
        glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(x, shapes[shape].restHeight * scale, z));
        world = glm::rotate(world, yaw, glm::vec3(0, 1, 0));
        if (shape == 2) world = glm::rotate(world, glm::radians(60.0f), glm::vec3(1, 0, 0));  // stand the torus up
        // Every fifth object is mirrored (x negated): the renderer must flip its front face to cull it right.
        const float mirror = i % 5 == 4 ? -1.0f : 1.0f;
        world = glm::scale(world, glm::vec3(scale * mirror, scale, scale));
        scene.draws.push_back({uint32_t(prim), world, normalMatrixOf(world)});
    }
    computeBounds(scene);
    addLights(scene, halfExtent);
    scene.cameras.push_back(makeCamera(halfExtent));
    return scene;
}

}  // namespace facet::render
