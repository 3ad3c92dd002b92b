// min and max on floats, signed ints (negative values), uints (large values) and vectors.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = asuint(min(1.5, -2.5));
    outputBuffer[1] = asuint(max(1.5, -2.5));
    outputBuffer[2] = uint(min(-7, 3));
    outputBuffer[3] = uint(max(-7, -3));
    outputBuffer[4] = min(0xFFFFFFF0u, 5u);
    outputBuffer[5] = max(0xFFFFFFF0u, 5u);
    int3 v = min(int3(1, 5, -9), int3(4, 2, -10));
    outputBuffer[6] = uint(v.x + v.y * 10 + v.z * 100 + 2000);
    float2 w = max(float2(1, 8), float2(3, 2));
    outputBuffer[7] = asuint(w.x * w.y);
}
