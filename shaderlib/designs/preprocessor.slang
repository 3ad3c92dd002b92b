// The `preprocessor` design: the host specializes by text. It pastes a prelude before this file,
//     #define MATERIAL_TYPE StandardMaterialT<5>
//     #define LIGHT_ENV_TYPE LightPair<DirectionalLight, LightArray<PointLight, 4>>
//     #define USE_QUAD_LIGHTS 1          (only when the light type mentions QuadLight)
// and compiles the result as a new module, once per combination. Parameters are loose globals (one block,
// the `$Globals` of the program). The math is the blocks design's: the same shadeSurface.
module preprocessor;

import shading;
import lambertian_material;
import textured_lambertian;
import glossy_material;
import standard_material;
#if USE_QUAD_LIGHTS
import quad_light;
#endif

// Defaults so that the file checks on its own.
#ifndef MATERIAL_TYPE
#define MATERIAL_TYPE LambertianMaterial
#endif
#ifndef LIGHT_ENV_TYPE
#define LIGHT_ENV_TYPE DirectionalLight
#endif

Camera gCamera;
DrawTransform gDraw;
MATERIAL_TYPE gMaterial;
LIGHT_ENV_TYPE gLights;

// The draw's vertices to world and clip space.
[shader("vertex")]
VertexOutput preprocessorVertex(VertexInput input) {
    return transformVertex(input, gCamera.viewProj, gDraw.world, gDraw.normalMatrix);
}

// gMaterial under gLights, tone mapped.
[shader("fragment")]
float4 preprocessorFragment(SurfaceGeometry geom) : SV_Target {
    return shadePixel(gMaterial, gLights, geom, gCamera.position, gCamera.exposure);
}
