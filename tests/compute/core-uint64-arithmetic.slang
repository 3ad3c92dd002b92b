// uint64_t: wrap-around, logical shifts, bit operators, and conversions to and from 32-bit words.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint64_t x = 0xFFFFFFFFFFFFFFFFull;
    uint64_t y = x + 2;
    outputBuffer[0] = uint(y);
    outputBuffer[1] = uint(x >> 36);
    uint64_t z = (uint64_t(0xDEADBEEFu) << 32) | 0x12345678u;
    outputBuffer[2] = uint(z);
    outputBuffer[3] = uint(z >> 32);
    outputBuffer[4] = uint((z ^ x) >> 48);
    outputBuffer[5] = uint(z / 0x100000000ull);
    outputBuffer[6] = uint(z % 10ull);
    outputBuffer[7] = uint(uint64_t(4000000000u) * 2ull / 3ull);
}
