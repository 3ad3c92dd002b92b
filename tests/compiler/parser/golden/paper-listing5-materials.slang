// Listing 5 of the Slang paper: reflectance and pattern generation functions defined as types implementing
// the IBxDF and IMaterial interfaces. The paper elides the DisneyBRDF and RustedMetal bodies ("..."); a
// skeleton stands in for them here.

struct Lambertian : IBxDF
{
    float3 albedo;
    float3 eval(float3 wo, float3 wi)
    {
        return albedo / PI;
    }
}

struct TexturedLambertian : IMaterial
{
    typedef Lambertian Pattern;

    Texture2D albedoMap;
    SamplerState sampler;

    Lambertian evalPattern(SurfaceGeometry geom)
    {
        Lambertian bxdf;
        bxdf.albedo = albedoMap.Sample(sampler, geom.uv);
        return bxdf;
    }
}

struct DisneyBRDF : IBxDF
{
    float3 baseColor;
    float metallic;
    float roughness;
    float3 eval(float3 wo, float3 wi)
    {
        float3 h = normalize(wo + wi);
        float d = ggx(dot(h, float3(0, 0, 1)), roughness);
        return lerp(baseColor / PI, float3(d, d, d), metallic);
    }
}

struct RustedMetal : IMaterial
{
    typedef DisneyBRDF Pattern;
    Texture2D rustMap;
    SamplerState rustSampler;

    DisneyBRDF evalPattern(SurfaceGeometry)
    {
        DisneyBRDF brdf;
        brdf.baseColor = float3(0.5, 0.3, 0.2);
        brdf.metallic = 1.0;
        brdf.roughness = 0.6;
        return brdf;
    }
}
