// A texture and a sampler as `uniform` parameters of the entry point (bound by name like globals), sampled
// directly and through a helper function's parameters, beside a global texture fetched through the same
// helper family: on GL each pair the code uses, through any call, is one combined sampler.
//TEST_INPUT: Texture2D(size=4, content=gradient, format=R32_FLOAT, mipMaps=1):name=tGrad
//TEST_INPUT: Sampler:name=samp
//TEST_INPUT: Texture2D(size=4, content=gradient, format=R32_FLOAT, mipMaps=1):name=gGrad
Texture2D<float> gGrad;
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

uint scaled(float v) { return uint(round(v * 510.0)); }

// The texel x of row 0, at its centre (a linear sampler reads it alone).
float texel(Texture2D<float> t, SamplerState s, int x) { return t.SampleLevel(s, float2((x + 0.5) / 4.0, 0.125), 0); }
float fetched(Texture2D<float> t, int x) { return t.Load(int3(x, 0, 0)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID, uniform Texture2D<float> tGrad, uniform SamplerState samp) {
    outputBuffer[0] = scaled(tGrad.SampleLevel(samp, float2(0.375, 0.125), 0));  // texel 1
    outputBuffer[1] = scaled(texel(tGrad, samp, 2));
    outputBuffer[2] = scaled(texel(tGrad, samp, 3));
    outputBuffer[3] = scaled(fetched(tGrad, 1));
    outputBuffer[4] = scaled(texel(gGrad, samp, 0));  // a global texture with the entry's sampler
    outputBuffer[5] = scaled(texel(gGrad, samp, 2));
    outputBuffer[6] = scaled(fetched(gGrad, 3));
    outputBuffer[7] = scaled(tGrad.SampleLevel(samp, float2(0.25, 0.125), 0));   // halfway between 0 and 1
}
