// EXPECT_ERROR: 'inputBuffer' (a StorageBuffer slot of block '$Globals') has no //TEST_INPUT
// Every buffer the program declares needs a directive.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<int> inputBuffer;
RWStructuredBuffer<int> outputBuffer;
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = inputBuffer[id.x]; }
