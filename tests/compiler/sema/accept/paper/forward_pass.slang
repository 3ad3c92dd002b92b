// The paper's listing 3: the fragment entry point, generic in its material and its lighting environment,
// each passed as a parameter block. The host specializes it (TexturedLambertian with a LightPair of a
// directional light and a LightArray of point lights, say).
module forward_pass;

import material;
import light_composites;
import quad_light;
import lights;

struct Camera {
    float4x4 viewProj;
    float3 position;
};

ParameterBlock<Camera> gCamera;

[shader("fragment")]
float4 forwardPass<M : IMaterial, L : ILightEnv>(
    uniform ParameterBlock<M> material,
    uniform ParameterBlock<L> lights,
    SurfaceGeometry geom) : SV_Target
{
    float3 wo = normalize(gCamera.position - geom.position);
    M.Pattern pattern = material.evalPattern(geom);
    float3 color = lights.illuminate(pattern, geom, wo);
    return float4(color, 1);
}

// The environment a scene would bind: the sun, sixteen point lights and a quad light, all in one type.
typedef LightPair<LightPair<DirectionalLight, LightArray<PointLight, 16> >, QuadLight> SceneLights;

float3 shadeScene(SceneLights env, TexturedLambertian mat, SurfaceGeometry geom, float3 wo) {
    return env.illuminate(mat.evalPattern(geom), geom, wo);
}
