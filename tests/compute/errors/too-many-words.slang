// EXPECT_ERROR: size mismatch: 2 words (8 bytes) for 'gScale' (int) of 4 bytes
// Uniform data larger than the field it is written to is refused.
//TEST_INPUT:uniform(data=[1 2]):name=gScale
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
uniform int gScale;
RWStructuredBuffer<int> outputBuffer;
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = gScale; }
