// The quad light evaluated on the GPU for a list of cases (facet_quad_light_tests): each case is 8 float4s
// (corners 0-3; position + BxDF kind; normal + roughness; wo + metallic; color + radiance scale). Each result
// pair is (through QuadLight.illuminate, i.e. the BxDF's extension; through the free function).
module quad_eval;

import bxdf;
import quad_light;

StructuredBuffer<float4> gCases;
RWStructuredBuffer<float4> gResults;

static const int kCaseWords = 8;

[numthreads(64, 1, 1)]
void quadEval(uint3 id : SV_DispatchThreadID) {
    int base = int(id.x) * kCaseWords;
    QuadLight light;
    for (int i = 0; i < 4; i++) light.corners[i] = gCases[base + i].xyz;
    light.color = gCases[base + 7].xyz;
    light.intensity = gCases[base + 7].w;
    float3 radiance = light.color * light.intensity;
    SurfaceGeometry geom;
    geom.position = gCases[base + 4].xyz;
    geom.normal = gCases[base + 5].xyz;
    geom.uv = float2(0, 0);
    geom.tangent = float4(1, 0, 0, 1);
    float3 wo = gCases[base + 6].xyz;
    int kind = int(gCases[base + 4].w);
    float roughness = gCases[base + 5].w;
    float metallic = gCases[base + 6].w;
    float3 generic = float3(0, 0, 0);
    float3 direct = float3(0, 0, 0);
    if (kind == 0) {
        Lambertian b;
        b.albedo = float3(1, 1, 1);
        generic = light.illuminate(b, geom, wo);
        direct = quadLightLambertian(light.corners, radiance, geom, b.albedo);
    } else if (kind == 1) {
        GgxSpecular b;
        b.f0 = float3(1, 1, 1) * metallic;  // the f0 of the case rides in the metallic slot
        b.roughness = roughness;
        generic = light.illuminate(b, geom, wo);
        direct = quadLightGgx(light.corners, radiance, geom, wo, b);
    } else {
        MetallicRoughness b;
        b.baseColor = float3(0.8, 0.5, 0.2);
        b.metallic = metallic;
        b.roughness = roughness;
        b.occlusion = 1.0;
        generic = light.illuminate(b, geom, wo);
        direct = quadLightMetallicRoughness(light.corners, radiance, geom, wo, b);
    }
    gResults[int(id.x) * 2] = float4(generic, 0);
    gResults[int(id.x) * 2 + 1] = float4(direct, 0);
}
