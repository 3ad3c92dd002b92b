// Comparison sampling as Slang's tests write it: a `depth` texture (D32_FLOAT, the red channel of the content
// as a float) and SamplerComparisonState slots given a plain `Sampler` or `Sampler(depthCompare)`; both compare
// with Less (the reference < the texel gives 1). At texel centres the result is the texel's comparison.
//TEST_INPUT: Texture2D(size=4, content=gradient, depth, mipMaps=1):name=tDepth
Texture2D<float> tDepth;
//TEST_INPUT: Sampler:name=cmp
SamplerComparisonState cmp;
//TEST_INPUT: set cmp2 = Sampler(depthCompare)
SamplerComparisonState cmp2;

//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    float2 uv = float2((float(id.x) + 0.5) / 4.0, 0.125);
    float a = tDepth.SampleCmpLevelZero(cmp, uv, 0.5);
    float b = tDepth.SampleCmpLevelZero(cmp2, uv, 0.2);
    outputBuffer[id.x] = uint(round(a)) + 10 * uint(round(b));
}
