// WaveGetLaneCount, WaveGetLaneIndex, WaveIsFirstLane: each thread writes flags that hold whatever the lane count.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(16, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint n = WaveGetLaneCount();
    uint lane = WaveGetLaneIndex();
    uint flags = 0;
    if (n >= 1 && n <= 128) flags |= 1;
    if (lane < n) flags |= 2;
    if (WaveIsFirstLane() == (lane == 0)) flags |= 4;
    if (WaveReadLaneFirst(lane) == 0) flags |= 8;
    outputBuffer[dispatchThreadID.x] = flags;
}
