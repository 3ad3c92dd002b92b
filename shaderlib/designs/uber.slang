// The `uber` design, the way the paper's original renderer was written: one non-generic shader for every
// material and light, driven by data. Everything is in one parameter block: the camera, the draw transform,
// the material as a short array of tagged layers (a loop and a branch per layer), its five textures, and the
// lights as a tagged union (a loop and a branch per light). Each case builds the library's own structs
// (PointLight, Lambertian, ...) and calls their methods, so this shader computes the same math as the blocks
// and preprocessor designs. It must be edited for every new light or BxDF kind: that is its weakness.
module uber;

import frame;
import material;
import lights;

// The quad case calls quad_light's free functions (quadLightLambertian, quadLightGgx,
// quadLightMetallicRoughness), the ones QuadLight's own illuminate uses, so the designs agree.
import quad_light;

// Layer tags (UberLayer.tag).
static const int kUberLayerLambertian = 0;          // Lambertian { albedo = color (* base color texture) }
static const int kUberLayerGgxSpecular = 1;         // GgxSpecular { f0 = color, roughness }
static const int kUberLayerMetallicRoughness = 2;   // MetallicRoughness { baseColor = color, metallic, roughness }

// Light tags (UberLight.tag).
static const int kUberLightDirectional = 0;
static const int kUberLightPoint = 1;
static const int kUberLightSpot = 2;
static const int kUberLightAmbient = 3;
static const int kUberLightQuad = 4;

// UberMaterial.flags: the bits of StandardMaterialT's kFeatures, tested at run time here.
static const int kUberBaseColorTexture = 1;
static const int kUberMetallicRoughnessTexture = 2;
static const int kUberNormalTexture = 4;
static const int kUberOcclusionTexture = 8;
static const int kUberEmissive = 16;
static const int kUberAlphaMask = 32;    // discard below alphaCutoff (alpha = baseAlpha * base color texture .a)
static const int kUberAlphaBlend = 64;   // alpha out for blending
static const int kUberUvTransform = 128; // textures read at uvTransform * (uv, 1)

// Capacities of the fixed arrays.
static const int kMaxUberLayers = 4;
static const int kMaxUberLights = 32;

// One BxDF of a material; the layers' contributions are summed.
struct UberLayer {
    float3 color;
    int tag;
    float roughness;
    float metallic;
};

// A material: its live layers and the flags of its textures and terms.
struct UberMaterial {
    int layerCount;
    int flags;
    float normalScale;
    float occlusionStrength;
    float3 emissiveFactor;
    float baseAlpha;
    float alphaCutoff;
    float3 uvTransform0;
    float3 uvTransform1;
    UberLayer layers[kMaxUberLayers];
};

// Any light: the fields its tag uses are those of the library struct of that kind (direction is where a
// directional light's light travels and a spot light's axis; corners and color * intensity for a quad).
struct UberLight {
    float3 position;
    int tag;
    float3 direction;
    float intensity;
    float3 color;
    float range;
    float innerConeCos;
    float outerConeCos;
    float3 corners[4];
};

// Everything one draw needs.
struct UberParams {
    Camera camera;
    DrawTransform transform;
    UberMaterial material;
    int lightCount;
    UberLight lights[kMaxUberLights];
    Texture2D baseColorTexture;
    Texture2D metallicRoughnessTexture;
    Texture2D normalTexture;
    Texture2D occlusionTexture;
    Texture2D emissiveTexture;
    SamplerState materialSampler;
};

ParameterBlock<UberParams> gParams;

// StandardMaterialT.textureUv, tested at run time.
float2 uberTextureUv(float2 uv) {
    if ((gParams.material.flags & kUberUvTransform) != 0)
        return float2(dot(gParams.material.uvTransform0, float3(uv, 1.0)),
                      dot(gParams.material.uvTransform1, float3(uv, 1.0)));
    return uv;
}

// A punctual or ambient light of the union applied to one BxDF, through the library's light structs.
float3 uberPunctual<B : IBxDF>(UberLight light, B bxdf, SurfaceGeometry geom, float3 wo) {
    switch (light.tag) {
        case kUberLightDirectional: {
            DirectionalLight d;
            d.direction = light.direction;
            d.intensity = light.intensity;
            d.color = light.color;
            return d.illuminate(bxdf, geom, wo);
        }
        case kUberLightPoint: {
            PointLight p;
            p.position = light.position;
            p.range = light.range;
            p.color = light.color;
            p.intensity = light.intensity;
            return p.illuminate(bxdf, geom, wo);
        }
        case kUberLightSpot: {
            SpotLight s;
            s.position = light.position;
            s.range = light.range;
            s.direction = light.direction;
            s.intensity = light.intensity;
            s.color = light.color;
            s.innerConeCos = light.innerConeCos;
            s.outerConeCos = light.outerConeCos;
            return s.illuminate(bxdf, geom, wo);
        }
        case kUberLightAmbient: {
            AmbientLight a;
            a.color = light.color;
            return a.illuminate(bxdf, geom, wo);
        }
        default:
            return float3(0.0, 0.0, 0.0);
    }
}

// One layer lit by one light: the BxDF of the layer's tag, then the light's case (quad lights per BxDF).
float3 uberLayerLight(UberLayer layer, UberLight light, SurfaceGeometry geom, float3 wo, float3 baseTexel,
                      float4 metallicRoughnessTexel, float occlusion) {
    float3 radiance = light.color * light.intensity;
    if (layer.tag == kUberLayerLambertian) {
        Lambertian b;
        b.albedo = layer.color * baseTexel;
        if (light.tag == kUberLightQuad)
            return quadLightLambertian(light.corners, radiance, geom, b.albedo);
        return uberPunctual(light, b, geom, wo);
    }
    if (layer.tag == kUberLayerGgxSpecular) {
        GgxSpecular b;
        b.f0 = layer.color;
        b.roughness = layer.roughness;
        if (light.tag == kUberLightQuad)
            return quadLightGgx(light.corners, radiance, geom, wo, b);
        return uberPunctual(light, b, geom, wo);
    }
    if (layer.tag == kUberLayerMetallicRoughness) {
        MetallicRoughness b;
        b.baseColor = layer.color * baseTexel;
        b.metallic = layer.metallic * metallicRoughnessTexel.b;
        b.roughness = layer.roughness * metallicRoughnessTexel.g;
        b.occlusion = occlusion;
        if (light.tag == kUberLightQuad)
            return quadLightMetallicRoughness(light.corners, radiance, geom, wo, b);
        return uberPunctual(light, b, geom, wo);
    }
    return float3(0.0, 0.0, 0.0);
}

// The draw's vertices to world and clip space.
[shader("vertex")]
VertexOutput uberVertex(VertexInput input) {
    return transformVertex(input, gParams.camera.viewProj, gParams.transform.world, gParams.transform.normalMatrix);
}

// The material's layers under every live light, plus emission, tone mapped.
[shader("fragment")]
float4 uberFragment(SurfaceGeometry interpolated) : SV_Target {
    int flags = gParams.material.flags;
    // StandardMaterialT.opacity, tested at run time.
    float opacity = 1.0;
    if ((flags & (kUberAlphaMask | kUberAlphaBlend)) != 0) {
        opacity = gParams.material.baseAlpha;
        if ((flags & kUberBaseColorTexture) != 0)
            opacity = opacity * gParams.baseColorTexture.Sample(gParams.materialSampler, uberTextureUv(interpolated.uv)).a;
        if ((flags & kUberAlphaMask) != 0)
            opacity = opacity >= gParams.material.alphaCutoff ? 1.0 : 0.0;
    }
    if (opacity <= 0.0)
        discard;
    SurfaceGeometry geom = fragmentGeometry(interpolated);
    if ((flags & kUberNormalTexture) != 0)
        geom = perturbNormal(geom, gParams.normalTexture.Sample(gParams.materialSampler, uberTextureUv(geom.uv)).rgb,
                             gParams.material.normalScale);
    float3 wo = viewDirection(geom, gParams.camera.position);

    float3 baseTexel = float3(1.0, 1.0, 1.0);
    if ((flags & kUberBaseColorTexture) != 0)
        baseTexel = gParams.baseColorTexture.Sample(gParams.materialSampler, uberTextureUv(geom.uv)).rgb;
    float4 metallicRoughnessTexel = float4(1.0, 1.0, 1.0, 1.0);
    if ((flags & kUberMetallicRoughnessTexture) != 0)
        metallicRoughnessTexel = gParams.metallicRoughnessTexture.Sample(gParams.materialSampler, uberTextureUv(geom.uv));
    float occlusion = 1.0;
    if ((flags & kUberOcclusionTexture) != 0)
        occlusion = occlusionFromTexel(gParams.occlusionTexture.Sample(gParams.materialSampler, uberTextureUv(geom.uv)).r,
                                       gParams.material.occlusionStrength);

    float3 color = float3(0.0, 0.0, 0.0);
    int lightCount = min(gParams.lightCount, kMaxUberLights);
    int layerCount = min(gParams.material.layerCount, kMaxUberLayers);
    for (int l = 0; l < lightCount; l++) {
        UberLight light = gParams.lights[l];
        for (int k = 0; k < layerCount; k++)
            color += uberLayerLight(gParams.material.layers[k], light, geom, wo, baseTexel, metallicRoughnessTexel,
                                    occlusion);
    }
    if ((flags & kUberEmissive) != 0)
        color += gParams.material.emissiveFactor *
                 gParams.emissiveTexture.Sample(gParams.materialSampler, uberTextureUv(geom.uv)).rgb;
    return float4(encodeOutput(color, gParams.camera.exposure), opacity);
}
