// Literal suffixes: f/F and l/L on floats, u/U, l, ll and ul on integers, a float from an integer with f.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = asuint(1.5f);
    outputBuffer[1] = asuint(2.5F);
    outputBuffer[2] = uint(2.25L * 4);
    outputBuffer[3] = 4000000000U;
    outputBuffer[4] = uint(5ll << 33 >> 32);
    outputBuffer[5] = uint(7UL);
    outputBuffer[6] = asuint(3f);
    outputBuffer[7] = 0x10u + 10;
}
