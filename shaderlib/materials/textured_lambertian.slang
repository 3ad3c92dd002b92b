// A diffuse material whose albedo comes from a texture, tinted (the paper's TexturedLambertian).
module textured_lambertian;

__exported import material;

// albedo = tint * albedoMap(uv).rgb.
struct TexturedLambertian : IMaterial {
    Texture2D albedoMap;
    SamplerState albedoSampler;
    float3 tint;

    typedef Lambertian Pattern;

    SurfaceGeometry shadingGeometry(SurfaceGeometry geom) { return geom; }

    Lambertian evalPattern(SurfaceGeometry geom) {
        Lambertian b;
        b.albedo = tint * albedoMap.Sample(albedoSampler, geom.uv).rgb;
        return b;
    }

    float3 emission(SurfaceGeometry geom) { return float3(0.0, 0.0, 0.0); }
    float opacity(SurfaceGeometry geom) { return 1.0; }
};
