// StructuredBuffer<float4> and RWStructuredBuffer<int2>: vector elements, swizzled reads.
//TEST_INPUT:ubuffer(data=[1.0 2.0 3.0 4.0  -1.0 -2.0 -3.0 -4.0], stride=16):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=8):out,name=outputBuffer
StructuredBuffer<float4> inputBuffer;
RWStructuredBuffer<int2> outputBuffer;

[numthreads(2, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float4 v = inputBuffer[dispatchThreadID.x];
    outputBuffer[dispatchThreadID.x] = int2(v.wz * 10) + int2(v.x, v.y);
}
