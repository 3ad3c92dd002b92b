// length, distance and normalize on vectors whose results are exact (3-4-5 and 2-3-6-7 triangles).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = uint(round(length(float2(3, 4)) * 1000));
    outputBuffer[1] = uint(round(length(float3(2, 3, 6)) * 1000));
    outputBuffer[2] = uint(round(distance(float3(1, 1, 1), float3(3, 4, 7)) * 1000));
    float3 n = normalize(float3(2, 3, 6));
    outputBuffer[3] = uint(round(n.x * 7000));
    outputBuffer[4] = uint(round(n.y * 7000));
    outputBuffer[5] = uint(round(length(normalize(float4(1, 2, 3, 4))) * 1000));
}
