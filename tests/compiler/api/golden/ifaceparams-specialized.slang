//REFLECT-ENTRY: computeMain compute
//REFLECT-SPECIALIZE: Sun,Lambert,Textured,Spot
// Interface-typed parameters specialized (the arguments: the globals in declaration order, then the entry
// point's): gMaterial's Lambert data follows the ordinary globals (gExposure) in $Globals, Slang's pending
// data; ParameterBlock<IMaterial> holds Textured in place (its own set, its texture in it); the entry point's
// `uniform ILight` follows its ordinary uniform parameter.
interface IMaterial { float3 shade(float3 n); }
struct Lambert : IMaterial { float3 albedo; float3 shade(float3 n) { return albedo * n.y; } }
struct Textured : IMaterial {
    Texture2D<float4> map;
    SamplerState sampler;
    float gain;
    float3 shade(float3 n) { return map.SampleLevel(sampler, n.xy, 0).xyz * gain; }
}
interface ILight { float power(); }
struct Sun : ILight { float p; float power() { return p; } }
struct Spot : ILight { float p; float angle; float power() { return p * angle; } }

type_param TLight : ILight;
IMaterial gMaterial;
uniform float gExposure;
ParameterBlock<IMaterial> gSecond;
RWStructuredBuffer<float4> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uniform float gain, uniform ILight light) {
    TLight key;
    float3 c = gMaterial.shade(float3(0, 1, 0)) + gSecond.shade(float3(0, 1, 0));
    outputBuffer[0] = float4(c * gExposure * gain * light.power() * key.power(), 1);
}
