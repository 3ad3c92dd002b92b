// EXPECT_ERROR: size mismatch: the ubuffer's stride is 4 bytes
// A ubuffer's stride must be the element's std430 stride (float4: 16 bytes).
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float4> outputBuffer;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[0] = float4(1, 2, 3, 4); }
