// WaveActiveAllTrue, WaveActiveAnyTrue, WaveActiveAllEqual, WaveActiveBallot and WaveActiveCountBits.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(16, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint n = WaveGetLaneCount();
    uint lane = WaveGetLaneIndex();
    uint flags = 0;
    if (WaveActiveAllTrue(lane < n)) flags |= 1;
    if (WaveActiveAnyTrue(lane == 0) && !WaveActiveAnyTrue(lane == n)) flags |= 2;
    if (WaveActiveAllEqual(5) && (n == 1 || !WaveActiveAllEqual(lane))) flags |= 4;
    uint4 b = WaveActiveBallot(true);
    uint low = n >= 32 ? 0xFFFFFFFFu : (1u << n) - 1u;
    if (b.x == low) flags |= 8;
    if (WaveActiveCountBits(true) == n) flags |= 16;
    if (WaveActiveCountBits(lane % 2 == 0) == (n + 1) / 2) flags |= 32;
    if ((WaveActiveBallot(lane == 1).x >> 1) == (n > 1 ? 1u : 0u)) flags |= 64;
    outputBuffer[dispatchThreadID.x] = flags;
}
