// glTF 2.0's metallic-roughness material, one struct for every combination of its textures: each term is in
// or out by a bit of kFeatures, and specialization folds the tests, so a variant without a term has none of
// its code (its texture fields stay in the layout, so one block layout serves every variant of a scene's
// material; the renderer binds a 1x1 default texture to the unused ones).
module standard_material;

__exported import material;

// kFeatures bits of StandardMaterialT.
static const int kStandardBaseColorTexture = 1;          // baseColorFactor *= baseColorTexture
static const int kStandardMetallicRoughnessTexture = 2;  // roughness *= .g, metallic *= .b
static const int kStandardNormalTexture = 4;             // tangent-space normal map, scaled by normalScale
static const int kStandardOcclusionTexture = 8;          // ambient *= 1 + occlusionStrength * (.r - 1)
static const int kStandardEmissive = 16;                 // emission = emissiveFactor * emissiveTexture
static const int kStandardAlphaMask = 32;                // opacity = alpha >= alphaCutoff ? 1 : 0 (glTF MASK)
static const int kStandardAlphaBlend = 64;               // opacity = alpha (glTF BLEND; the host blends)
static const int kStandardUvTransform = 128;             // textures read at uvTransform * (uv, 1) (KHR_texture_transform)
static const int kStandardAllFeatures = 31;              // every texture and term; opaque

// The glTF metallic-roughness material; the pattern is MetallicRoughness.
struct StandardMaterialT<let kFeatures : int> : IMaterial {
    float4 baseColorFactor;
    float metallicFactor;
    float roughnessFactor;
    float3 emissiveFactor;
    float normalScale;
    float occlusionStrength;
    float alphaCutoff;
    float3 uvTransform0;  // the two rows of KHR_texture_transform's offset * rotation * scale
    float3 uvTransform1;
    Texture2D baseColorTexture;
    Texture2D metallicRoughnessTexture;
    Texture2D normalTexture;
    Texture2D occlusionTexture;
    Texture2D emissiveTexture;
    SamplerState materialSampler;

    typedef MetallicRoughness Pattern;

    // Where every texture of the material is read (one transform for all of them).
    float2 textureUv(float2 uv) {
        if ((kFeatures & kStandardUvTransform) != 0)
            return float2(dot(uvTransform0, float3(uv, 1.0)), dot(uvTransform1, float3(uv, 1.0)));
        return uv;
    }

    SurfaceGeometry shadingGeometry(SurfaceGeometry geom) {
        if ((kFeatures & kStandardNormalTexture) != 0)
            return perturbNormal(geom, normalTexture.Sample(materialSampler, textureUv(geom.uv)).rgb, normalScale);
        return geom;
    }

    MetallicRoughness evalPattern(SurfaceGeometry geom) {
        MetallicRoughness b;
        b.baseColor = baseColorFactor.rgb;
        b.metallic = metallicFactor;
        b.roughness = roughnessFactor;
        b.occlusion = 1.0;
        if ((kFeatures & kStandardBaseColorTexture) != 0)
            b.baseColor = b.baseColor * baseColorTexture.Sample(materialSampler, textureUv(geom.uv)).rgb;
        if ((kFeatures & kStandardMetallicRoughnessTexture) != 0) {
            float4 mr = metallicRoughnessTexture.Sample(materialSampler, textureUv(geom.uv));
            b.roughness = b.roughness * mr.g;
            b.metallic = b.metallic * mr.b;
        }
        if ((kFeatures & kStandardOcclusionTexture) != 0)
            b.occlusion = occlusionFromTexel(occlusionTexture.Sample(materialSampler, textureUv(geom.uv)).r, occlusionStrength);
        return b;
    }

    float3 emission(SurfaceGeometry geom) {
        if ((kFeatures & kStandardEmissive) != 0)
            return emissiveFactor * emissiveTexture.Sample(materialSampler, textureUv(geom.uv)).rgb;
        return float3(0.0, 0.0, 0.0);
    }

    // alpha = baseColorFactor.a * baseColorTexture.a; opaque variants ignore it (glTF OPAQUE).
    float opacity(SurfaceGeometry geom) {
        if ((kFeatures & (kStandardAlphaMask | kStandardAlphaBlend)) == 0)
            return 1.0;
        float alpha = baseColorFactor.a;
        if ((kFeatures & kStandardBaseColorTexture) != 0)
            alpha = alpha * baseColorTexture.Sample(materialSampler, textureUv(geom.uv)).a;
        if ((kFeatures & kStandardAlphaMask) != 0)
            return alpha >= alphaCutoff ? 1.0 : 0.0;
        return alpha;
    }
};

// Every term on: the material of a glTF file that uses all five textures.
typedef StandardMaterialT<31> StandardMaterial;
