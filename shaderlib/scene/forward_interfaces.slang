// The `interfaces` design: the forward pass of the `blocks` design written the way a Slang application
// declares its light environment and material, as interface-typed shader parameters (Slang's existential
// parameters) instead of generic entry points. `ParameterBlock<IMaterial> gMaterial` and
// `ParameterBlock<ILightEnv> gLightEnv` are the program's global specialization parameters, in declaration
// order: the host gives their concrete types (a material type, a light environment type) when it compiles a
// variant, and each block then holds that type's data and resources in place. Blocks: the camera, the draw's
// transform, the material, the lights.
module forward_interfaces;

__exported import shading;
import lambertian_material;
import textured_lambertian;
import glossy_material;
import standard_material;

ParameterBlock<Camera> gCamera;
ParameterBlock<DrawTransform> gDraw;
ParameterBlock<IMaterial> gMaterial;
ParameterBlock<ILightEnv> gLightEnv;

[shader("vertex")]
VertexOutput forwardVertex(VertexInput input) {
    return transformVertex(input, gCamera.viewProj, gDraw.world, gDraw.normalMatrix);
}

// One surface point of the material lit by the light environment, tone mapped with the camera's exposure:
// the same shadePixel as every other design.
[shader("fragment")]
float4 forwardFragment(SurfaceGeometry geom) : SV_Target {
    return shadePixel(gMaterial, gLightEnv, geom, gCamera.position, gCamera.exposure);
}
