// Integer and float literals: hexadecimal, unsigned suffix, float suffix, exponents, leading dot.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = 0xDEADBEEF;
    outputBuffer[1] = 4000000000u;
    outputBuffer[2] = asuint(1.5f);
    outputBuffer[3] = asuint(2.5e2);
    outputBuffer[4] = asuint(.125);
    outputBuffer[5] = asuint(-0.0f);
}
