// WaveActiveMin, WaveActiveMax and the bitwise reductions WaveActiveBitAnd/BitOr/BitXor.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(16, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint n = WaveGetLaneCount();
    uint lane = WaveGetLaneIndex();
    uint flags = 0;
    if (WaveActiveMin(lane) == 0) flags |= 1;
    if (WaveActiveMax(lane) == n - 1) flags |= 2;
    if (WaveActiveMin(-float(lane)) == -float(n - 1)) flags |= 4;
    uint all = n >= 32 ? 0xFFFFFFFFu : (1u << n) - 1u;
    if (WaveActiveBitOr(1u << (lane % 32)) == all) flags |= 8;
    if (WaveActiveBitAnd(lane | 0x100u) == 0x100u) flags |= 16;
    if (WaveActiveBitXor(lane == 1 ? 6u : 0u) == 6u) flags |= 32;
    if (WaveActiveMax(int(lane) - 100) == int(n) - 101) flags |= 64;
    outputBuffer[dispatchThreadID.x] = flags;
}
