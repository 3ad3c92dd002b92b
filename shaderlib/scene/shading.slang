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

// One pixel: discarded where the material is fully transparent, else the shaded color tone mapped with the
// exposure and the material's opacity as alpha (used only by blended draws).
float4 shadePixel<M : IMaterial, L : ILightEnv>(M material, L lights, SurfaceGeometry interpolated,
                                                float3 cameraPosition, float exposure) {
    float opacity = material.opacity(interpolated);
    if (opacity <= 0.0)
        discard;
    float3 color = shadeSurface(material, lights, interpolated, cameraPosition);
    return float4(encodeOutput(color, exposure), opacity);
}
