// asdouble(lo, hi): a double from the two 32-bit halves of its bits (scalar and vector forms).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    double one = asdouble(0u, 0x3FF00000u);
    double pi = asdouble(0x54442D18u, 0x400921FBu);
    double2 v = asdouble(uint2(0, 0), uint2(0x40000000u, 0xC0100000u));
    outputBuffer[0] = uint(one * 10);
    outputBuffer[1] = uint(pi * 1000000000.0l);
    outputBuffer[2] = uint(v.x);
    outputBuffer[3] = uint(-v.y);
    outputBuffer[4] = uint(asdouble(0u, 0x41E00000u) / 2.0l);
    outputBuffer[5] = asdouble(0u, 0x3FF00000u) == 1.0l ? 1u : 0u;
    outputBuffer[6] = uint(asdouble(1u, 0x3FF00000u) > 1.0l ? 1u : 0u);
    outputBuffer[7] = uint(asdouble(0u, 0x40240000u));
}
