// WavePrefixSum, WavePrefixProduct and WavePrefixCountBits: exclusive scans in lane order.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(16, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint lane = WaveGetLaneIndex();
    uint flags = 0;
    if (WavePrefixSum(1u) == lane) flags |= 1;
    if (WavePrefixSum(lane) == lane * (lane - 1) / 2 || lane == 0 && WavePrefixSum(lane) == 0) flags |= 2;
    if (WavePrefixCountBits(true) == lane) flags |= 4;
    if (WavePrefixCountBits(lane % 2 == 1) == lane / 2) flags |= 8;
    if (WavePrefixProduct(2u) == (1u << lane)) flags |= 16;
    if (WavePrefixSum(1.0) == float(lane)) flags |= 32;
    outputBuffer[dispatchThreadID.x] = flags;
}
