// mad, and the scalar forms of max/min/abs chained with arithmetic.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = mad(2.0, 3.0, 4.0);
    float3 m = mad(float3(1, 2, 3), float3(2, 2, 2), float3(0.5, 0.5, 0.5));
    outputBuffer[1] = m.x + m.y + m.z;
    outputBuffer[2] = max(abs(-3.0), min(10.0, 4.5));
}
