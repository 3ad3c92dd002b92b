// Listing 6 of the Slang paper: a lighting environment is a type implementing ILightEnv; a single light
// source is a simple case of one. PointLight, elided in the paper, is written out here.

interface ILightEnv
{
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo);
}

struct DirectionalLight : ILightEnv
{
    float3 direction;
    float3 intensity;
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo)
    {
        return integrateSingleRay(
            bxdf, geom, wo, direction, intensity);
    }
}

struct PointLight : ILightEnv
{
    float3 position;
    float3 intensity;
    float3 illuminate<B : IBxDF>(B bxdf, SurfaceGeometry geom, float3 wo)
    {
        float3 delta = position - geom.P;
        float distanceSquared = dot(delta, delta);
        return integrateSingleRay(bxdf, geom, wo, delta * rsqrt(distanceSquared), intensity / distanceSquared);
    }
}
