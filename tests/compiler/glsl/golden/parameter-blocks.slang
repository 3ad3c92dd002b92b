//FACETC-ARGS: -entry fsMain -stage fragment
// Parameter blocks with nested structs and resources: a block's plain data is one uniform block holding a
// struct without its resources; the resources are globals named by their paths (material_layers_tex), an array
// of structs holding textures is a texture array; a nested ParameterBlock has a set (GL range) of its own and a
// nested ConstantBuffer a uniform-buffer slot in its parent's.
struct Layer { Texture2D tex; float weight; };
struct Tuning { float exposure; float gamma; };
struct Sky {
    TextureCube cube; SamplerState s; float intensity;
    float4 color(float3 dir) { return cube.Sample(s, dir) * intensity; }
};
struct Material {
    float4 tint;
    Layer layers[2];
    SamplerState sampler;
    ConstantBuffer<Tuning> tuning;
    ParameterBlock<Sky> sky;
    float4 layered(float2 uv) {
        float4 sum = 0;
        for (int i = 0; i < 2; ++i) sum += layers[i].tex.Sample(sampler, uv) * layers[i].weight;
        return sum * tint;
    }
};
struct Camera { float4x4 viewProj; float3 position; };
ParameterBlock<Camera> gCamera;
ParameterBlock<Material> gMaterial;
ConstantBuffer<Tuning> gPost;  // a loose ConstantBuffer: a uniform-buffer slot of the loose parameters

[shader("fragment")]
float4 fsMain(float2 uv : TEXCOORD0, float3 worldPos : POSITION) : SV_Target {
    float3 dir = normalize(worldPos - gCamera.position) * gCamera.viewProj[1][gMaterial.tint.x > 0 ? 1 : 2];
    float4 c = gMaterial.layered(uv) + gMaterial.sky.color(dir);
    return pow(c * gMaterial.tuning.exposure * gPost.exposure, 1.0 / gMaterial.tuning.gamma);
}
