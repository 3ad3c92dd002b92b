// select(c, a, b): scalar and elementwise vector selection (both values evaluated, as Slang defines it).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int a = 3, b = -3;
    outputBuffer[0] = select(a > b, a, b);
    outputBuffer[1] = select(a < b, a, b);
    int3 v = select(bool3(true, false, true), int3(1, 2, 3), int3(10, 20, 30));
    outputBuffer[2] = v.x;
    outputBuffer[3] = v.y;
    outputBuffer[4] = v.z;
    float2 f = select(float2(1, -1) > 0, float2(0.5, 0.5), float2(4, 4));
    outputBuffer[5] = int(f.x * 10 + f.y);
    outputBuffer[6] = select(true, 7, 8);
    outputBuffer[7] = int(select(false, 1.5, 2.5) * 2);
}
