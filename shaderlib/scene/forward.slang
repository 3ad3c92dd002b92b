// The `blocks` design: a forward pass generic in its material and its lighting environment, each a parameter
// block, specialized by the host per (material type, light environment type). Block 0 is the camera, block 1
// the draw's transform, blocks 2 and 3 the material and the lights.
module forward;

__exported import shading;
import lambertian_material;
import textured_lambertian;
import glossy_material;
import standard_material;

ParameterBlock<Camera> gCamera;
ParameterBlock<DrawTransform> gDraw;

// World and clip position, normal, uv and tangent of one vertex.
[shader("vertex")]
VertexOutput forwardVertex(VertexInput input) {
    return transformVertex(input, gCamera.viewProj, gDraw.world, gDraw.normalMatrix);
}

// One surface point of material M lit by L, tone mapped with the camera's exposure.
[shader("fragment")]
float4 forwardFragment<M : IMaterial, L : ILightEnv>(uniform ParameterBlock<M> material,
                                                     uniform ParameterBlock<L> lights,
                                                     SurfaceGeometry geom) : SV_Target {
    // The blocks read as their M and L: the same shadePixel as the preprocessor design.
    return shadePixel(material, lights, geom, gCamera.position, gCamera.exposure);
}
