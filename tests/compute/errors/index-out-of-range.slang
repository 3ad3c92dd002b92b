// EXPECT_ERROR: index 4 is out of range
// Array indices in a field path are checked against the array's size.
//TEST_INPUT:uniform(data=[1]):name=gValues[4]
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
cbuffer Values { int gValues[4]; };
RWStructuredBuffer<int> outputBuffer;
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = gValues[id.x]; }
