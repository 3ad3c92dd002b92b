// groupshared memory and GroupMemoryBarrierWithGroupSync: each thread reads what its neighbour wrote.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

groupshared int gShared[8];

[numthreads(8, 1, 1)]
void computeMain(uint3 groupThreadID : SV_GroupThreadID) {
    uint i = groupThreadID.x;
    gShared[i] = int(i * i);
    GroupMemoryBarrierWithGroupSync();
    int neighbour = gShared[(i + 1) % 8];
    GroupMemoryBarrierWithGroupSync();
    gShared[i] = neighbour + 1;
    GroupMemoryBarrierWithGroupSync();
    outputBuffer[i] = gShared[(i + 7) % 8] * 100 + neighbour;
}
