// Two cbuffers side by side, each filled by its own directive.
//TEST_INPUT:cbuffer(data=[100 0 0 0]):name=First
//TEST_INPUT:cbuffer(data=[7 0 0 0]):name=Second
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
cbuffer First { int gBase; };
cbuffer Second { int gStep; };
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[dispatchThreadID.x] = gBase + gStep * int(dispatchThreadID.x);
}
