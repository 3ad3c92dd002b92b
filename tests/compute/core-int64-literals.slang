// 64-bit literal suffixes: ll, ull (any case and order of u and l), hexadecimal 64-bit literals.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int64_t a = 0x123456789ll;
    uint64_t b = 18446744073709551615ull;
    uint64_t c = 0x8000000000000000ULL;
    int64_t d = -9000000000LL;
    outputBuffer[0] = uint(a >> 32);
    outputBuffer[1] = uint(a);
    outputBuffer[2] = uint(b >> 32);
    outputBuffer[3] = uint(c >> 63);
    outputBuffer[4] = uint(d / 1000000000ll);
    outputBuffer[5] = uint(d % 1000000000ll);
    outputBuffer[6] = uint(5ull * 3llu);
    outputBuffer[7] = uint(d < 0 ? 1 : 0);
}
