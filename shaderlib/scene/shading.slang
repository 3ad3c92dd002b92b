// The shading of one surface point by a material and a lighting environment, generic in both: the code the
// blocks and preprocessor designs share (the uber design spells the same steps out per tag).
module shading;

__exported import frame;
__exported import material;
__exported import light_composites;

// Normal mapping, pattern generation, lighting, then emission once.
float3 shadeSurface<M : IMaterial, L : ILightEnv>(M material, L lights, SurfaceGeometry interpolated,
                                                  float3 cameraPosition) {
    SurfaceGeometry geom = material.shadingGeometry(fragmentGeometry(interpolated));
    float3 wo = viewDirection(geom, cameraPosition);
    M.Pattern pattern = material.evalPattern(geom);
    return lights.illuminate(pattern, geom, wo) + material.emission(geom);
}
