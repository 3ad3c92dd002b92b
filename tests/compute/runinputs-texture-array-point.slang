// An array of texture handles given as `[Texture2D(...), Texture2D(...)]` (one texture per element, as Slang's
// harness binds them) and a `Sampler(filteringMode=point)`: point sampling reads the texel the coordinate
// falls in, where the default linear sampler would mix neighbours.
//TEST_INPUT: set textures = [ Texture2D(size=4, content=zero, format=R32_FLOAT, mipMaps=1), Texture2D(size=4, content=gradient, format=R32_FLOAT, mipMaps=1) ]
Texture2D<float> textures[2];
//TEST_INPUT: Sampler(filteringMode=point):name=pointSampler
SamplerState pointSampler;
//TEST_INPUT: Sampler:name=linearSampler
SamplerState linearSampler;

//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

uint scaled(float v) { return uint(round(v * 510.0)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    outputBuffer[0] = scaled(textures[1].SampleLevel(pointSampler, float2(0.26, 0.1), 0));  // texel 1
    outputBuffer[1] = scaled(textures[1].SampleLevel(pointSampler, float2(0.49, 0.1), 0));  // texel 1
    outputBuffer[2] = scaled(textures[1].SampleLevel(pointSampler, float2(0.51, 0.1), 0));  // texel 2
    outputBuffer[3] = scaled(textures[1].SampleLevel(linearSampler, float2(0.5, 0.1), 0));  // mean of 1 and 2
    outputBuffer[4] = scaled(textures[0].SampleLevel(pointSampler, float2(0.9, 0.9), 0));
    outputBuffer[5] = scaled(textures[1].SampleLevel(pointSampler, float2(0.9, 0.9), 0));   // texel 3
}
