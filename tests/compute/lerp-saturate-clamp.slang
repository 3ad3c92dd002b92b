// lerp, saturate and clamp on scalars and vectors, with values inside and outside the range.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = lerp(2.0, 10.0, 0.25);
    float2 l = lerp(float2(0, 8), float2(4, 0), float2(0.5, 0.75));
    outputBuffer[1] = l.x;
    outputBuffer[2] = l.y;
    outputBuffer[3] = saturate(1.5);
    outputBuffer[4] = saturate(-0.5);
    outputBuffer[5] = saturate(0.375);
    outputBuffer[6] = clamp(7.0, 1.0, 5.0);
    float3 c = clamp(float3(-1, 2, 9), float3(0, 0, 0), float3(4, 4, 4));
    outputBuffer[7] = c.x + c.y * 10 + c.z * 100;
}
