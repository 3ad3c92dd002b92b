// InterlockedAdd on a RWStructuredBuffer element from every thread, with and without the original value.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(8, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    InterlockedAdd(outputBuffer[0], i + 1);
    uint original;
    InterlockedAdd(outputBuffer[1], 1, original);
    // Every thread got a distinct ticket 0..7: mark it.
    InterlockedAdd(outputBuffer[2 + original], 1);
}
