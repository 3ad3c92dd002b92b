// Entry points with their system-value and varying semantics, stage attributes, [numthreads],
// loop and branch attributes, [mutating] and groupshared memory: a vertex, a fragment and a compute shader.
struct VertexIn {
    float3 position : POSITION;
    float3 normal : NORMAL;
    float2 uv : TEXCOORD0;
    uint vertexId : SV_VertexID;
    uint instanceId : SV_InstanceID;
};

struct VertexOut {
    float4 position : SV_Position;
    float3 normal : NORMAL;
    float2 uv : TEXCOORD0;
    nointerpolation uint instance : TEXCOORD1;
};

cbuffer Frame { float4x4 gViewProj; float4x4 gInstances[64]; };
Texture2D gAlbedo;
SamplerState gSampler;

[shader("vertex")]
VertexOut vertexMain(VertexIn v) {
    VertexOut o;
    float4 world = mul(gInstances[v.instanceId], float4(v.position, 1));
    o.position = mul(gViewProj, world);
    o.normal = v.normal;
    o.uv = v.uv + float(v.vertexId) * 0;
    o.instance = v.instanceId;
    return o;
}

[shader("fragment")]
float4 fragmentMain(VertexOut i, bool frontFace : SV_IsFrontFace) : SV_Target {
    float3 n = normalize(frontFace ? i.normal : -i.normal);
    [branch]
    if (i.uv.x < 0) return float4(n, 1);
    return gAlbedo.Sample(gSampler, i.uv) * saturate(n.z);
}

struct Stats {
    uint maxValue;
    [mutating]
    void add(uint v) { maxValue = max(maxValue, v); }
};

groupshared float gsTile[8][8];

RWTexture2D<float4> gOutput;

[shader("compute")]
[numthreads(8, 8, 1)]
void blurMain(uint3 dtid : SV_DispatchThreadID, uint3 gtid : SV_GroupThreadID, uint3 gid : SV_GroupID, uint gindex : SV_GroupIndex) {
    gsTile[gtid.y][gtid.x] = gOutput[dtid.xy].r;
    GroupMemoryBarrierWithGroupSync();
    float sum = 0;
    Stats stats;
    stats.maxValue = gid.x;
    [unroll]
    for (int y = 0; y < 8; ++y) {
        [unroll(8)]
        for (int x = 0; x < 8; ++x) sum += gsTile[y][x];
    }
    stats.add(gindex);
    gOutput[dtid.xy] = float4(sum / 64, float(stats.maxValue), 0, 1);
}
