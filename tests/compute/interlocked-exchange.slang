// InterlockedCompareExchange elects exactly one winner; InterlockedExchange returns the previous value.
//TEST_INPUT:ubuffer(data=[0 0], stride=4):name=scratch
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> scratch;
RWStructuredBuffer<uint> outputBuffer;

[numthreads(8, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint id = dispatchThreadID.x + 1;
    uint previous;
    InterlockedCompareExchange(scratch[0], 0, id, previous);
    if (previous == 0) InterlockedAdd(outputBuffer[0], 1);           // only the winner sees 0
    if (previous >= 1 && previous <= 8) InterlockedAdd(outputBuffer[1], 1);  // the others see the winner's id
    uint old;
    InterlockedExchange(scratch[1], 5, old);
    InterlockedAdd(outputBuffer[2], old);  // the first sees 0, all others 5
    // The winner's id is in scratch[0]; whichever thread won, it is one of 1..8.
    AllMemoryBarrierWithGroupSync();
    if (id == 1) outputBuffer[3] = (scratch[0] >= 1 && scratch[0] <= 8) ? 1 : 0;
}
