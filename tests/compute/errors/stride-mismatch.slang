// EXPECT_ERROR: stride 6 is not a multiple of 4 bytes
// A ubuffer's stride is a whole number of 32-bit words. (A stride smaller than the element's is no error: the
// data is raw words, as in Slang's harness.)
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=6):out,name=outputBuffer
RWStructuredBuffer<float4> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[0] = float4(1, 2, 3, 4); }
