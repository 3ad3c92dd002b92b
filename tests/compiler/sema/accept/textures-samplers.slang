// Textures and samplers in every shape a renderer binds: Sample, SampleLevel, SampleBias, SampleGrad,
// SampleCmp (shadow maps), Load, GetDimensions, offsets, typed textures and arrays of layers.
Texture2D gAlbedo;
Texture2D<float> gDepth;
Texture2D<float4> gNormals;
Texture2DArray gShadowCascades;
TextureCube gEnvironment;
TextureCube<float4> gIrradiance;
Texture3D gVolume;
Texture1D gRamp;
SamplerState gLinear;
SamplerState gPoint;
SamplerComparisonState gShadowSampler;

float4 surface(float2 uv, float lod) {
    float4 a = gAlbedo.Sample(gLinear, uv);
    float4 offset = gAlbedo.Sample(gLinear, uv, int2(1, 0));
    float4 b = gAlbedo.SampleLevel(gLinear, uv, lod);
    float4 c = gAlbedo.SampleBias(gLinear, uv, -0.5);
    float4 d = gAlbedo.SampleGrad(gLinear, uv, ddx(uv), ddy(uv));
    float depth = gDepth.Sample(gPoint, uv);
    float4 n = gNormals.Load(int3(int2(uv * 1024), 0));
    return a + offset + b + c + d + depth + n + gRamp.Sample(gLinear, uv.x);
}

float shadow(float3 shadowPos, int cascade) {
    float3 coord = float3(shadowPos.xy, cascade);
    float lit = gShadowCascades.SampleCmp(gShadowSampler, coord, shadowPos.z);
    lit += gShadowCascades.SampleCmpLevelZero(gShadowSampler, coord, shadowPos.z);
    return lit * 0.5;
}

float3 environment(float3 dir, float roughness) {
    float3 spec = gEnvironment.SampleLevel(gLinear, dir, roughness * 8).rgb;
    float3 diff = gIrradiance.Sample(gLinear, dir).rgb;
    float fog = gVolume.SampleLevel(gLinear, dir * 0.5 + 0.5, 0).a;
    return (spec + diff) * fog;
}

float2 texelSize() {
    uint w, h;
    gAlbedo.GetDimensions(w, h);
    uint mw, mh, levels;
    gAlbedo.GetDimensions(0, mw, mh, levels);
    uint aw, ah, layers;
    gShadowCascades.GetDimensions(aw, ah, layers);
    uint cw, ch;
    gEnvironment.GetDimensions(cw, ch);
    uint vw, vh, vd;
    gVolume.GetDimensions(vw, vh, vd);
    return 1.0 / float2(w + mw + aw + cw + vw, h + mh + ah + ch + vh + vd + levels + layers);
}

float4 loads(int2 pixel) {
    float4 texel = gAlbedo.Load(int3(pixel, 0));
    float4 layer = gShadowCascades.Load(int4(pixel, 1, 0));
    float4 voxel = gVolume.Load(int4(pixel, 3, 0));
    float4 indexed = gAlbedo[uint2(pixel)];
    return texel + layer + voxel + indexed;
}
