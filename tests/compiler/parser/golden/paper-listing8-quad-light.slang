// Listing 8 of the Slang paper: extending the shader system with an approximate area light. A new interface
// for surfaces that accept area lights, and extensions that make existing reflectance functions (and the
// IBxDF interface itself) conform to it. The DisneyBRDF extension, elided in the paper, is written out.

struct QuadLight : ILightEnv
{
    float3 vertices[4];
    float3 intensity;
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom,
                                 float3 wo)
    {
        return bxdf.acceptQuadLight(
            this,
            geometry,
            wo);
    }
}

interface IAcceptQuadLight
{
    float3 acceptQuadLight(
        QuadLight light,
        SurfaceGeometry geom,
        float3 wo);
}

extension IBxDF : IAcceptQuadLight {}

extension Lambertian : IAcceptQuadLight
{
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom,
                           float3 wo)
    {
        return albedo * LTC_Evaluate(light, geometry, wo,
                                     float3x3(1,0,0, 0,1,0, 0,0,1));
    }
}

extension DisneyBRDF : IAcceptQuadLight
{
    float3 acceptQuadLight(QuadLight light, SurfaceGeometry geom, float3 wo)
    {
        float3x3 minv = fetchLtcMatrix(roughness, dot(geom.n, wo));
        return baseColor * LTC_Evaluate(light, geom, wo, minv);
    }
}
