//FACETC-ARGS: -entry vs -stage vertex -entry fs -stage fragment
// Arrays of structs holding a texture and a sampler (one combined sampler array on GL, indexed like the
// struct array), a texture array sampled with one sampler at constant and run-time indices, out parameters
// of entry points, SV_VertexID and SV_Depth.
struct Layer {
    Texture2D tex; SamplerState s; float weight;
    float4 sample(float2 uv) { return tex.Sample(s, uv) * weight; }
};
struct Terrain { Layer layers[3]; Texture2D detail[2]; SamplerState detailSampler; };
ParameterBlock<Terrain> gTerrain;

[shader("vertex")]
void vs(float3 p : POSITION, uint vid : SV_VertexID, out float4 pos : SV_Position, out float2 uv : TEXCOORD0, out int layer : LAYER) {
    pos = float4(p, 1);
    uv = p.xy;
    layer = int(vid % 3);
}

[shader("fragment")]
float4 fs(float4 pos : SV_Position, float2 uv : TEXCOORD0, int layer : LAYER, out float depth : SV_Depth) : SV_Target {
    float4 c = gTerrain.layers[layer].sample(uv);
    c += gTerrain.detail[1].Sample(gTerrain.detailSampler, uv);
    c += gTerrain.detail[layer & 1].Sample(gTerrain.detailSampler, uv);
    depth = pos.z;
    return c;
}
