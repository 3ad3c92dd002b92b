// WaveReadLaneFirst and WaveReadLaneAt: reading another lane's value (ints, floats, vectors).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(16, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint n = WaveGetLaneCount();
    uint lane = WaveGetLaneIndex();
    uint id = dispatchThreadID.x;
    uint flags = 0;
    if (WaveReadLaneFirst(id) == id - lane) flags |= 1;
    if (WaveReadLaneAt(lane * 10, n - 1) == (n - 1) * 10) flags |= 2;
    if (WaveReadLaneAt(float(lane) + 0.5, 0) == 0.5) flags |= 4;
    int2 v = WaveReadLaneAt(int2(lane, -int(lane)), 1 % n);
    if (v.x == int(1 % n) && v.y == -int(1 % n)) flags |= 8;
    if (WaveReadLaneAt(id, lane) == id) flags |= 16;
    outputBuffer[dispatchThreadID.x] = flags;
}
