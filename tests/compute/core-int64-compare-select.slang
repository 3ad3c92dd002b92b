// int64_t and uint64_t comparisons, ?:, min, max and abs where 32 bits would overflow.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int64_t big = 0x100000000ll;
    int64_t small = 0xFFFFFFFFll;
    uint64_t top = 0x8000000000000000ull;
    outputBuffer[0] = big > small ? 1 : 0;
    outputBuffer[1] = -big < -small ? 1 : 0;
    outputBuffer[2] = top > 1ull ? 1 : 0;
    outputBuffer[3] = int(max(big, small) >> 32);
    outputBuffer[4] = int(min(-big, small) >> 32);
    outputBuffer[5] = int(abs(-big) >> 32);
    outputBuffer[6] = (big == small + 1) ? 1 : 0;
    outputBuffer[7] = int((big != small ? big : small) >> 31);
}
