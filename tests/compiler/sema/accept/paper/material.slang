// The paper's listing 4 and 5: a material is pattern generation, whose result (an associated type) is the
// BxDF to shade with. TexturedLambertian reads its albedo from a texture.
module material;

__exported import bxdf;

interface IMaterial {
    associatedtype Pattern : IBxDF;
    Pattern evalPattern(SurfaceGeometry geom);
};

struct TexturedLambertian : IMaterial {
    Texture2D albedoMap;
    SamplerState sampler;

    typedef Lambertian Pattern;

    Lambertian evalPattern(SurfaceGeometry geom) {
        Lambertian b;
        b.albedo = albedoMap.Sample(sampler, geom.uv).rgb;
        return b;
    }
};

// A material without textures, whose pattern is the Disney BRDF (a nested typealias this time).
struct ConstantDisney : IMaterial {
    float3 baseColor;
    float roughness;
    float metallic;

    typealias Pattern = DisneyBRDF;

    DisneyBRDF evalPattern(SurfaceGeometry geom) {
        DisneyBRDF b;
        b.baseColor = baseColor;
        b.roughness = roughness;
        b.metallic = metallic;
        return b;
    }
};
