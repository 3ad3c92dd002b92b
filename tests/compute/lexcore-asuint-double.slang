// asuint(double, out uint low, out uint high): the two words of a double, for scalars and vectors.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    double d = 1.5;
    uint lo, hi;
    asuint(d, lo, hi);
    outputBuffer[0] = lo;
    outputBuffer[1] = hi;
    double2 v = double2(asdouble(0x12345678u, 0x40090000u), -2.0);
    uint2 los, his;
    asuint(v, los, his);
    outputBuffer[2] = los.x;
    outputBuffer[3] = his.x;
    outputBuffer[4] = los.y;
    outputBuffer[5] = his.y;
}
