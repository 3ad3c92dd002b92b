// any and all on bool vectors from comparisons, and on numeric vectors (nonzero is true).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float3 v = float3(1, -2, 3);
    outputBuffer[0] = any(v < 0) ? 1 : 0;
    outputBuffer[1] = all(v < 0) ? 1 : 0;
    outputBuffer[2] = all(v != 0) ? 1 : 0;
    outputBuffer[3] = any(int3(0, 0, 0)) ? 1 : 0;
    outputBuffer[4] = all(int2(5, -1)) ? 1 : 0;
    outputBuffer[5] = any(float4(0, 0, 0.5, 0)) ? 1 : 0;
}
