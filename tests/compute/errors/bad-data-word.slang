// EXPECT_ERROR: bad-data-word.slang:4:32: error: '0x1G' is not a number
// A malformed data word is reported at its line and column.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
//TEST_INPUT:ubuffer(data=[1 2 0x1G 4], stride=4):name=inputBuffer
StructuredBuffer<int> inputBuffer;
RWStructuredBuffer<int> outputBuffer;
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = inputBuffer[id.x]; }
