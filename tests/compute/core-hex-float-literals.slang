// Hexadecimal float literals: 0x1p-24, fractions (0x1.8p1), upper-case P, signs, suffixes.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = asuint(0x1p-24);
    outputBuffer[1] = asuint(0x1.8p1);
    outputBuffer[2] = asuint(0xAP+2);
    outputBuffer[3] = asuint(0x1.fffffep127f);
    outputBuffer[4] = asuint(-0x0.8p0);
    outputBuffer[5] = asuint(0x10p-4);
    outputBuffer[6] = uint(0x1p4 * 2);
    outputBuffer[7] = uint(double(0x1p40l) / 0x1p30l);
}
