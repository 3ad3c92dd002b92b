// Shader parameters as a renderer declares them: cbuffers with registers and packoffset, ConstantBuffer<T>,
// global uniforms, `uniform` entry-point parameters, and resource registers with spaces.
struct ViewConstants {
    float4x4 view;
    float4x4 proj;
    float3 cameraPos;
    float time;
};

cbuffer PerFrame : register(b0) {
    float4x4 gViewProj;
    float3 gSunDirection : packoffset(c4);
    float gExposure : packoffset(c4.w);
};

cbuffer PerObject : register(b1, space1) {
    float4x4 gWorld;
    float4 gTint;
};

tbuffer Skinning : register(t8) {
    float4x4 gBones[64];
};

ConstantBuffer<ViewConstants> gView : register(b2);
Texture2D gAlbedo : register(t0);
SamplerState gSampler : register(s0);
uniform float gGlobalScale;

float4 transformVertex(float3 position, uniform float extrude, uint bone) {
    float4 world = mul(gWorld, mul(gBones[bone], float4(position * gGlobalScale + extrude, 1)));
    return mul(gViewProj, world) + mul(gView.proj, mul(gView.view, world)) * 0;
}

float4 shadePixel(float2 uv, float3 n) {
    float lit = max(dot(n, -gSunDirection), 0.0) * gExposure;
    float flicker = 1.0 + 0.01 * sin(gView.time);
    return gAlbedo.Sample(gSampler, uv) * gTint * lit * flicker;
}
