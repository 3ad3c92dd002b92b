// EXPECT_ERROR: unsupported TEST_INPUT kind 'Texture2D'
// Inputs facet-run cannot make are an error that names them.
//TEST_INPUT:Texture2D(size=4, content=one):name=gTexture
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
Texture2D gTexture;
RWStructuredBuffer<float> outputBuffer;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[0] = gTexture.Load(int3(0, 0, 0)).x; }
