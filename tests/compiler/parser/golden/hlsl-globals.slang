// HLSL global declarations: constant and texture buffers with register and packoffset annotations, resources
// with registers and spaces, static constants, groupshared memory, uniforms, ConstantBuffer and
// ParameterBlock parameters (generic ones included), Vulkan attributes.

cbuffer PerFrame : register(b0)
{
    float4x4 viewProj : packoffset(c0);
    float3 cameraPos : packoffset(c4);
    float time : packoffset(c4.w);
};

tbuffer Lookup : register(t8, space1)
{
    float4 table[64];
}

Texture2D<float4> gAlbedo : register(t0);
TextureCube gEnvironment : register(ps_5_0, t1);
SamplerState gLinear : register(s0, space2);
RWStructuredBuffer<uint> gCounters : register(u0);
StructuredBuffer<Light> gLights;
RWTexture2D<float4> gOutput;

static const float PI = 3.14159265f;
static const uint kTileSize = 16, kTileCount = kTileSize * kTileSize;
static float3 gDirections[4] = { float3(1, 0, 0), float3(0, 1, 0), float3(0, 0, 1), float3(1, 1, 1) };
groupshared float gCache[kTileSize][kTileSize];
uniform float4 gTint;
extern const int gExternal;

ConstantBuffer<PerView> gView;
ParameterBlock<Material<TexturedLambertian>> gMaterial;
ParameterBlock<LightArray<PointLight, 4>> gLightEnv;

[[vk::binding(0, 1)]] Texture2D gBound;
[vk::push_constant] ConstantBuffer<Push> gPush;
row_major float4x4 gWorld;
column_major float3x3 gNormalMatrix;
