// EXPECT_ERROR: 'gScale' (int) is not a storage buffer: a ubuffer cannot fill it
// A value of the wrong kind for its parameter is refused.
//TEST_INPUT:ubuffer(data=[1], stride=4):name=gScale
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
uniform int gScale;
RWStructuredBuffer<int> outputBuffer;
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = gScale; }
