//FACETC-ARGS: -entry vsMain -stage vertex -entry fsMain -stage fragment
// Explicit varying locations: `[[vk::location(n)]]` and GLSL-style `layout(location = n)` on fields and
// parameters (the others keep counting in declaration order), dual-source blending outputs
// `[[vk::location(0), vk::index(1)]]`, and `layout(...)` qualifiers Slang accepts on globals: binding and set
// (Facet assigns bindings itself, by the parameter-block layout), row_major / column_major.
struct VsOut {
    float4 position : SV_Position;
    [[vk::location(3)]] float3 normal : NORMAL;
    float2 uv : TEXCOORD0;
    layout(location = 5) float4 color : COLOR;
};
cbuffer Frame {
    layout(column_major) float2x2 rotation;
    float4 tint;
};
layout(binding = 2, set = 0) Texture2D albedo;
[[vk::binding(3, 0)]] SamplerState linearSampler;

[shader("vertex")]
VsOut vsMain([[vk::location(1)]] float3 position : POSITION, layout(location = 0) float2 uv : TEXCOORD0) {
    VsOut o;
    o.position = float4(mul(rotation, position.xy), position.z, 1.0);
    o.normal = float3(0, 0, 1);
    o.uv = uv;
    o.color = tint;
    return o;
}

struct FsOut {
    [[vk::location(0), vk::index(0)]] float4 color : SV_Target0;
    [[vk::location(0), vk::index(1)]] float4 blend : SV_Target1;
};

[shader("fragment")]
FsOut fsMain(VsOut v) {
    FsOut o;
    o.color = albedo.Sample(linearSampler, v.uv) * v.color;
    o.blend = float4(v.normal, 1.0);
    return o;
}
