// Compute system values of one group of 4x2x2 threads: SV_GroupIndex (flattened, x fastest), SV_GroupThreadID,
// SV_GroupID and SV_DispatchThreadID, as uint, uint3 and narrower vectors, in parameters and a struct.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

struct Ids {
    uint3 local : SV_GroupThreadID;
    uint3 group : SV_GroupID;
};

[numthreads(4, 2, 2)]
void computeMain(uint index : SV_GroupIndex, Ids ids, uint2 global : SV_DispatchThreadID, uint gx : SV_GroupID) {
    uint flat = ids.local.x + 4 * ids.local.y + 8 * ids.local.z;
    outputBuffer[index] = (flat == index ? 1000u : 0u) + ids.local.x * 100 + global.y * 10 + ids.group.x + gx;
}
