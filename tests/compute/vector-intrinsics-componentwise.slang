// Intrinsics apply per component on vectors: floor, abs, max, saturate, step on a float4.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float4 v = float4(-1.5, 0.25, 2.75, -0.5);
    float4 r = floor(v) + abs(v) + max(v, 0.0) + saturate(v) + step(0.0, v);
    outputBuffer[dispatchThreadID.x] = r[dispatchThreadID.x];
}
