// `mask ? a : b` with a vector condition selects component by component (HLSL, Slang): vector and scalar
// branches, a numeric vector as the condition, and float, int and uint results.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int3 a = int3(1, 2, 3) + int(dispatchThreadID.x);
    int3 b = a > 1 ? a : -a;
    outputBuffer[0] = b.x;
    outputBuffer[1] = b.y;
    outputBuffer[2] = b.z;
    float4 f = float4(0.5, -1.5, 2.0, -0.25);
    float4 g = f < 0.0 ? 0.0 : f * 2.0;
    outputBuffer[3] = int(g.x * 4);
    outputBuffer[4] = int(g.y * 4);
    outputBuffer[5] = int(g.z * 4);
    outputBuffer[6] = int(g.w * 4);
    int2 mask = int2(0, 7);
    uint2 u = mask ? uint2(10, 20) : 5u;
    outputBuffer[7] = int(u.x);
    outputBuffer[8] = int(u.y);
    bool2 both = bool2(true, false);
    int2 picked = both ? 1 : int2(8, 9);
    outputBuffer[9] = picked.x;
    outputBuffer[10] = picked.y;
    outputBuffer[11] = all((a == 2) ? true : false) ? 1 : 0;
}
