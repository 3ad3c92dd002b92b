// C-style casts: (int) of a float, (float) of an int, (uint) of a negative int, casts of vectors.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float f = 7.9;
    int n = -3;
    outputBuffer[0] = (uint)(int)f;
    outputBuffer[1] = asuint((float)n / 2);
    outputBuffer[2] = (uint)n;
    int3 v = (int3)float3(1.5, -1.5, 2.99);
    outputBuffer[3] = (uint)(v.x + v.y * 10 + v.z * 100 + 1000);
    float2 w = (float2)int2(3, 4);
    outputBuffer[4] = asuint(w.x / w.y);
}
