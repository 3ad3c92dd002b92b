//REFLECT-ENTRY: vertexMain vertex
//REFLECT-ENTRY: fragmentMain fragment
// A vertex + fragment program: a camera block of plain data, a material block with textures, samplers, a
// texture array and a nested constant buffer, a nested parameter block. One layout both stages agree on;
// GL combines each (texture, sampler) pair the code uses into one texture unit.
struct Camera {
    float4x4 viewProj;
    float3 position;
};

struct Tuning {
    float exposure;
    float gamma;
};

struct Detail {
    Texture2D detailMap;
    SamplerState detailSampler;
    float detailScale;
};

struct Material {
    float4 baseColor;
    Texture2D albedoMap;
    Texture2D normalMap;
    Texture2D layers[2];
    SamplerState linearSampler;
    SamplerState pointSampler;
    ConstantBuffer<Tuning> tuning;
    ParameterBlock<Detail> detail;
};

ParameterBlock<Camera> gCamera;
ParameterBlock<Material> gMaterial;

struct VertexOut {
    float4 position : SV_Position;
    float2 uv : TEXCOORD0;
};

[shader("vertex")]
VertexOut vertexMain(float3 position : POSITION, float2 uv : TEXCOORD0) {
    VertexOut o;
    o.position = mul(gCamera.viewProj, float4(position, 1));
    o.uv = uv;
    return o;
}

[shader("fragment")]
float4 fragmentMain(VertexOut v) : SV_Target {
    float4 albedo = gMaterial.albedoMap.Sample(gMaterial.linearSampler, v.uv);
    float4 normal = gMaterial.normalMap.Sample(gMaterial.pointSampler, v.uv);
    float4 layer = gMaterial.layers[1].Sample(gMaterial.linearSampler, v.uv);
    float4 detail = gMaterial.detail.detailMap.Sample(gMaterial.detail.detailSampler, v.uv) * gMaterial.detail.detailScale;
    float4 color = gMaterial.baseColor * albedo * normal.w + layer + detail;
    return pow(color * gMaterial.tuning.exposure, 1.0 / gMaterial.tuning.gamma);
}
