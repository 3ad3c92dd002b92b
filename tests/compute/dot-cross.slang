// dot of float2/3/4 and cross of float3, on small integers (exact).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float3 a = float3(1, 2, 3);
    float3 b = float3(4, -5, 6);
    float3 c = cross(a, b);
    outputBuffer[0] = dot(a, b);
    outputBuffer[1] = dot(float2(3, 4), float2(3, 4));
    outputBuffer[2] = dot(float4(1, 1, 1, 1), float4(1, 2, 3, 4));
    outputBuffer[3] = c.x;
    outputBuffer[4] = c.y;
    outputBuffer[5] = c.z;
}
