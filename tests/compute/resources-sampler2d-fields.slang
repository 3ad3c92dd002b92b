// Combined texture-samplers as fields: in ParameterBlocks' structs beside plain data (before and after it),
// and passed to functions (a Sampler2D parameter), each bound as its own combined binding.
//TEST_INPUT: TextureSampler2D(size=4, content=one):name=material.albedo
//TEST_INPUT: TextureSampler2D(size=2, content=zero):name=material.mask
//TEST_INPUT: uniform(data=[3.0]):name=material.scale
//TEST_INPUT: TextureSampler2D(size=8, content=one):name=extra.tex
//TEST_INPUT: uniform(data=[5]):name=extra.bias
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
struct Material {
    Sampler2D albedo;
    float scale;
    Sampler2D<float> mask;
};
struct Extra {
    uint bias;
    Sampler2D tex;
};
ParameterBlock<Material> material;
ParameterBlock<Extra> extra;
RWStructuredBuffer<uint> outputBuffer;

float brightness(Sampler2D s, float2 uv) { return s.SampleLevel(uv, 0.0).x; }

uint width(Sampler2D s) {
    uint w, h;
    s.GetDimensions(w, h);
    return w;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = uint(round(material.albedo.SampleLevel(float2(0.5, 0.5), 0.0).y * material.scale * 100.0));
    outputBuffer[1] = uint(round(material.mask.SampleLevel(float2(0.5, 0.5), 0.0) * 100.0)) + 17;
    outputBuffer[2] = uint(round(extra.tex.SampleLevel(float2(0.1, 0.9), 0.0).w * 10.0)) + extra.bias;
    outputBuffer[3] = uint(round(brightness(material.albedo, float2(0.3, 0.3)) * 40.0));
    outputBuffer[4] = width(extra.tex) * 10 + width(material.albedo);
    outputBuffer[5] = uint(round(extra.tex.Load(int3(7, 0, 0)).x * 6.0));
}
