// EXPECT_ERROR: unknown name 'outputBufer'
// A misspelt parameter name is an error that names it (and lists the parameters there are).
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBufer
RWStructuredBuffer<int> outputBuffer;
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = 1; }
