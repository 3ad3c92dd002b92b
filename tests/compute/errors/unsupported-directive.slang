// EXPECT_ERROR: the TEST_INPUT form 'TextureSampler2D' of Slang's harness is not supported by facet-run
// Inputs facet-run cannot make are an error that names them.
//TEST_INPUT:TextureSampler2D(size=4, content=one):name=gTexture
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
Sampler2D gTexture;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[0] = gTexture.SampleLevel(float2(0, 0), 0).x; }
