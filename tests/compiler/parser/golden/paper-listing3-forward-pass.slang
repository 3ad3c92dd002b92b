// Listing 3 of the Slang paper (He et al. 2018), with the generic-function example of its section 3.1 and
// the PerFrameData struct of section 3.5: a fragment shader entry point written as a function with generic
// type arguments, receiving its parameters through parameter blocks.

float3 integrateSingleRay<B : IBxDF>(B bxdf,
    SurfaceGeometry geom, float3 wi, float3 wo, float3 Li)
{
    return bxdf.eval(wo, wi) * Li * max(0, dot(wi, geom.n));
}

struct PerFrameData
{
    float3 viewPos;
    TextureCube envMap;
}

float3 forwardPass<M : IMaterial, L : ILightEnv>(
    ParameterBlock<Camera>   camera,
    ParameterBlock<M>        material,
    ParameterBlock<L>        lights,
    SurfaceGeometry          geometry)
{
    float3 viewDir = normalize(camera.P - geometry.P);
    M.Pattern bxdf = material.evalPattern(geometry);
    return lights.illuminate(bxdf, geometry, viewDir);
}
