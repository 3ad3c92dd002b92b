//FACETC-ARGS: -entry fsMain -stage fragment
// Textures and samplers: Vulkan keeps them separate and combines at each use (sampler2D(t, s)); GL gets one
// combined sampler per (texture, sampler) pair the layout lists, at its texture unit. Sample, SampleLevel,
// SampleGrad, SampleBias, SampleCmp, Gather, Load (texelFetch) and GetDimensions (textureSize), and
// loose uniforms.
Texture2D albedo;
Texture2D<float> heights;
TextureCube sky;
Texture2DArray<float4> layers;
SamplerState linearSampler;
SamplerState pointSampler;
SamplerComparisonState shadowSampler;
Texture2D shadowMap;
RWTexture2D<float4> debugImage;
// Loose uniforms: one std140 block with the layout's offsets (unusedScalar keeps its 4 bytes).
float4 tint;
float unusedScalar;
float exposure;

[shader("fragment")]
float4 fsMain(float2 uv : TEXCOORD0, float3 dir : DIRECTION) : SV_Target {
    float4 c = albedo.Sample(linearSampler, uv);
    c += albedo.Sample(pointSampler, uv, int2(1, 0));
    c += albedo.SampleLevel(linearSampler, uv, 2.0);
    c += albedo.SampleGrad(linearSampler, uv, ddx(uv), ddy(uv));
    c += albedo.SampleBias(linearSampler, uv, 0.5);
    float h = heights.Sample(linearSampler, uv);
    c.rgb += sky.Sample(linearSampler, dir).rgb * h;
    c += layers.Sample(linearSampler, float3(uv, 1));
    c.a *= shadowMap.SampleCmp(shadowSampler, uv, 0.5);
    c += albedo.Gather(pointSampler, uv);
    c += albedo.Load(int3(int2(uv * 16), 0));
    uint w, hgt;
    albedo.GetDimensions(w, hgt);
    c.x += float(w + hgt);
    debugImage[uint2(w / 2, hgt / 2)] = c;
    return c * tint * exposure;
}
