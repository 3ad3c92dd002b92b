// SV_DispatchThreadID, SV_GroupThreadID, SV_GroupID and SV_GroupIndex in a 2x2x2 group.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(2, 2, 2)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID, uint3 groupThreadID : SV_GroupThreadID,
                 uint3 groupID : SV_GroupID, uint groupIndex : SV_GroupIndex) {
    uint linear = dispatchThreadID.x + dispatchThreadID.y * 2 + dispatchThreadID.z * 4;
    outputBuffer[linear] = groupIndex * 1000 + groupThreadID.z * 100 + groupThreadID.y * 10 + groupThreadID.x +
                           (groupID.x + groupID.y + groupID.z) * 10000;
}
