//FACETC-ARGS: -entry computeMain -stage compute
// Combined texture-samplers (Sampler2D, SamplerCube, Sampler2DArray, Sampler1D as globals and as a
// ParameterBlock field): one GLSL sampler2D etc. on both targets, sampled directly (no sampler2D(t, s)
// construction on Vulkan, no combined pair on GL); a DepthTexture2D compared through a SamplerComparisonState;
// Texture1DArray and RWTexture1DArray.
Sampler2D albedo;
SamplerCube sky;
Sampler2DArray<float3> layers;
Sampler1D<float> ramp;
DepthTexture2D shadowMap;
SamplerComparisonState shadowSampler;
Texture1DArray<float4> lines;
SamplerState linearSampler;
RWTexture1DArray<float4> strips;
RWStructuredBuffer<float> outputBuffer;

struct Material {
    float roughness;
    Sampler2D normals;
};
ParameterBlock<Material> material;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float4 c = albedo.SampleLevel(float2(0.25, 0.75), 1.0);
    c += albedo.SampleGrad(float2(0.5, 0.5), float2(0.01, 0.0), float2(0.0, 0.01), int2(1, 0));
    c += albedo.Load(int3(1, 2, 0)) + albedo[uint2(3, 1)];
    c += sky.SampleLevel(float3(0.0, 1.0, 0.0), 0.0);
    float3 l = layers.SampleLevel(float3(0.5, 0.5, 2.0), 0.0);
    float r = ramp.SampleLevel(0.5, 0.0);
    float lit = shadowMap.SampleCmpLevelZero(shadowSampler, float2(0.5, 0.5), 0.25);
    float4 line = lines.SampleLevel(linearSampler, float2(0.5, 1.0), 0.0) + lines.Load(int3(2, 1, 0));
    strips[uint2(4, 1)] = line + strips[uint2(0, 0)];
    c += material.normals.SampleLevel(float2(0.5, 0.5), 0.0) * material.roughness;
    uint w, h, count, levels;
    albedo.GetDimensions(0, w, h, levels);
    layers.GetDimensions(w, h, count);
    strips.GetDimensions(w, count);
    outputBuffer[id.x] = c.x + l.y + r + lit + line.z + float(w + h + count + levels);
}
