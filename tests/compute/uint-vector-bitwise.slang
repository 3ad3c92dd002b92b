// Bitwise operators and shifts applied per component on uint4 vectors.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint4 a = uint4(0xF0u, 0x0Fu, 0xFFu, 0x100u);
    uint4 b = uint4(0x3Cu, 0x3Cu, 0x01u, 0x001u);
    uint4 r = ((a & b) | (a ^ b)) + (a << uint4(1, 2, 3, 4)) - (b >> 1u);
    outputBuffer[dispatchThreadID.x] = r[dispatchThreadID.x];
}
