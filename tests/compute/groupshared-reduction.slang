// A tree reduction in groupshared memory with barriers between the steps, and InterlockedAdd on groupshared.
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

groupshared uint gValues[16];
groupshared uint gCount;

[numthreads(16, 1, 1)]
void computeMain(uint3 groupThreadID : SV_GroupThreadID) {
    uint i = groupThreadID.x;
    if (i == 0) gCount = 0;
    gValues[i] = i * 3 + 1;
    GroupMemoryBarrierWithGroupSync();
    InterlockedAdd(gCount, i);
    for (uint stride = 8; stride > 0; stride /= 2) {
        if (i < stride) gValues[i] += gValues[i + stride];
        GroupMemoryBarrierWithGroupSync();
    }
    if (i == 0) {
        outputBuffer[0] = gValues[0];
        outputBuffer[1] = gCount;
    }
}
