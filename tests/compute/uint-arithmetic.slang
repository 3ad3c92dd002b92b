// Unsigned arithmetic wraps modulo 2^32; division and remainder are unsigned.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint zero = dispatchThreadID.x;
    uint big = 0xFFFFFFF0u + zero;
    outputBuffer[0] = big + 0x20u;
    outputBuffer[1] = zero - 1u;
    outputBuffer[2] = big / 16u;
    outputBuffer[3] = big % 7u;
    outputBuffer[4] = 65536u * 65537u;
    outputBuffer[5] = (zero + 5u) * 3u;
}
