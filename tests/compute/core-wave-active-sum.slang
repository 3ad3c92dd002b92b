// WaveActiveSum and WaveActiveProduct over a full wave (int, uint, float, a vector), checked against the lane count.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(16, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint n = WaveGetLaneCount();
    uint lane = WaveGetLaneIndex();
    uint flags = 0;
    if (WaveActiveSum(1u) == n) flags |= 1;
    if (WaveActiveSum(lane) == n * (n - 1) / 2) flags |= 2;
    if (WaveActiveSum(-1) == -int(n)) flags |= 4;
    if (WaveActiveSum(0.5) == float(n) * 0.5) flags |= 8;
    int2 v = WaveActiveSum(int2(1, 2));
    if (v.x == int(n) && v.y == 2 * int(n)) flags |= 16;
    if (WaveActiveProduct(lane == 0 ? 3u : 1u) == 3u) flags |= 32;
    outputBuffer[dispatchThreadID.x] = flags;
}
