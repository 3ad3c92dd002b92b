// countbits, firstbithigh, firstbitlow and reversebits on a few patterns.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint a = 0xF0F00001u + dispatchThreadID.x;
    outputBuffer[0] = countbits(a);
    outputBuffer[1] = countbits(0u);
    outputBuffer[2] = firstbithigh(0x00012345u);
    outputBuffer[3] = firstbitlow(0x00012340u);
    outputBuffer[4] = reversebits(1u);
    outputBuffer[5] = reversebits(0x0000F00Fu);
    outputBuffer[6] = firstbitlow(0u);
    outputBuffer[7] = countbits(0xFFFFFFFFu);
}
