// InterlockedOr, InterlockedAnd and InterlockedXor: each thread contributes its own bit.
//TEST_INPUT:ubuffer(data=[0 4294967295 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(8, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint bit = 1u << (dispatchThreadID.x * 2);
    InterlockedOr(outputBuffer[0], bit);
    InterlockedAnd(outputBuffer[1], ~bit);
    InterlockedXor(outputBuffer[2], bit | 1u);
}
