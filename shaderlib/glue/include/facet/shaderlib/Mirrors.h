#pragma once
// Host mirrors of the library's plain-data structs, byte for byte their std140 layout in a parameter block
// (padding written out), for renderers that upload a whole struct at the offset reflection gives.
// Matrices are row-major (docs/layout.md): m[row][column], column vectors (clip = viewProj * p).
// tests/shaderlib checks every offset and size against Session::parameterBlockLayout.
#include <cstdint>

#include "facet/shaderlib/ShaderLibrary.h"

namespace facet::shaderlib {

/// module frame: struct Camera.
struct Camera {
    float viewProj[4][4];
    float position[3];
    float exposure;
};
static_assert(sizeof(Camera) == 80);

/// module frame: struct DrawTransform (normalMatrix = inverse transpose of world).
struct DrawTransform {
    float world[4][4];
    float normalMatrix[4][4];
};
static_assert(sizeof(DrawTransform) == 128);

/// module lights: struct DirectionalLight.
struct DirectionalLight {
    float direction[3];
    float intensity;
    float color[3];
    float pad0;
};
static_assert(sizeof(DirectionalLight) == 32);

/// module lights: struct PointLight.
struct PointLight {
    float position[3];
    float range;
    float color[3];
    float intensity;
};
static_assert(sizeof(PointLight) == 32);

/// module lights: struct SpotLight.
struct SpotLight {
    float position[3];
    float range;
    float direction[3];
    float intensity;
    float color[3];
    float innerConeCos;
    float outerConeCos;
    float pad0[3];
};
static_assert(sizeof(SpotLight) == 64);

/// module lights: struct AmbientLight.
struct AmbientLight {
    float color[3];
    float pad0;
};
static_assert(sizeof(AmbientLight) == 16);

/// module light_composites: LightArray<L, N> (its count, then the lights from offset 16).
template <typename Light, int kCount>
struct LightArray {
    int32_t count;
    int32_t pad0[3];
    Light lights[kCount];
};
static_assert(sizeof(LightArray<PointLight, 4>) == 16 + 4 * 32);

/// module lambertian_material: struct LambertianMaterial.
struct LambertianMaterial {
    float albedo[3];
    float pad0;
};
static_assert(sizeof(LambertianMaterial) == 16);

/// module textured_lambertian: TexturedLambertian's plain data (the texture and sampler take no bytes).
struct TexturedLambertian {
    float tint[3];
    float pad0;
};
static_assert(sizeof(TexturedLambertian) == 16);

/// module glossy_material: struct GlossyMaterial.
struct GlossyMaterial {
    float f0[3];
    float roughness;
    float diffuse[3];
    float pad0;
};
static_assert(sizeof(GlossyMaterial) == 32);

/// module standard_material: StandardMaterialT<k>'s plain data, the same for every k.
struct StandardMaterial {
    float baseColorFactor[4];
    float metallicFactor;
    float roughnessFactor;
    float pad0[2];
    float emissiveFactor[3];
    float normalScale;
    float occlusionStrength;
    float alphaCutoff;
    float pad1[2];
    float uvTransform0[3];
    float pad2;
    float uvTransform1[3];
    float pad3;
};
static_assert(sizeof(StandardMaterial) == 96);

/// module uber: struct UberLayer.
struct UberLayer {
    float color[3];
    int32_t tag;
    float roughness;
    float metallic;
    float pad0[2];
};
static_assert(sizeof(UberLayer) == 32);

/// module uber: struct UberMaterial.
struct UberMaterial {
    int32_t layerCount;
    int32_t flags;
    float normalScale;
    float occlusionStrength;
    float emissiveFactor[3];
    float baseAlpha;
    float alphaCutoff;
    float pad0[3];
    float uvTransform0[3];
    float pad1;
    float uvTransform1[3];
    float pad2;
    UberLayer layers[kMaxUberLayers];
};
static_assert(sizeof(UberMaterial) == 208);

/// module uber: struct UberLight (a tagged union of every light kind).
struct UberLight {
    float position[3];
    int32_t tag;
    float direction[3];
    float intensity;
    float color[3];
    float range;
    float innerConeCos;
    float outerConeCos;
    float pad0[2];
    float corners[4][4];  // float3 corners[4]: std140 array stride 16 (the fourth float of each is padding)
};
static_assert(sizeof(UberLight) == 128);

/// module uber: UberParams' plain data (the five textures and the sampler take no bytes).
struct UberParams {
    Camera camera;
    DrawTransform transform;
    UberMaterial material;
    int32_t lightCount;
    int32_t pad0[3];
    UberLight lights[kMaxUberLights];
};
static_assert(sizeof(UberParams) == 80 + 128 + 208 + 16 + 32 * 128);

}  // namespace facet::shaderlib
