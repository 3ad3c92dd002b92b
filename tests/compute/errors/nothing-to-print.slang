// EXPECT_ERROR: no //TEST_INPUT buffer is marked 'out'
// A run with no `out` buffer would print nothing and prove nothing.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):name=outputBuffer
RWStructuredBuffer<int> outputBuffer;
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = 1; }
