//FACETC-ARGS: -entry fragmentMain -stage fragment
// Textures and samplers as `uniform` parameters of an entry point: bound like globals of the same names on
// both targets (on GL each texture-sampler pair the entry uses is one combined sampler), also when a helper
// function samples them, and a global pair sampled through the same helper.
Texture2D gDetail;
SamplerState gDetailSampler;

float4 sampleIt(Texture2D t, SamplerState s, float2 uv) { return t.Sample(s, uv); }

float4 fragmentMain(float2 uv : TEXCOORD0, uniform Texture2D albedo, uniform SamplerState linearSampler,
                    uniform Texture2D<float> mask, uniform float4 tint) : SV_Target {
    float4 base = albedo.Sample(linearSampler, uv);
    float m = mask.Load(int3(0, 0, 0));
    return base * tint * m + sampleIt(albedo, linearSampler, uv * 2.0) + sampleIt(gDetail, gDetailSampler, uv);
}
