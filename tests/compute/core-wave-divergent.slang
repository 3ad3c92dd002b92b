// Wave reductions inside a branch count only the lanes that take it.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(16, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint n = WaveGetLaneCount();
    uint lane = WaveGetLaneIndex();
    uint flags = 0;
    if (lane % 2 == 0) {
        if (WaveActiveSum(1u) == (n + 1) / 2) flags |= 1;
        if (WaveActiveCountBits(true) == (n + 1) / 2) flags |= 2;
        if (WavePrefixSum(1u) == lane / 2) flags |= 4;
        if (WaveActiveMax(lane) == ((n - 1) & ~1u)) flags |= 8;
    } else {
        if (WaveActiveSum(1u) == n / 2) flags |= 1;
        if (WaveReadLaneFirst(lane) == 1) flags |= 2;
        if (!WaveIsFirstLane() || lane == 1) flags |= 4;
        if (WaveActiveMin(lane) == 1) flags |= 8;
    }
    outputBuffer[dispatchThreadID.x] = flags;
}
