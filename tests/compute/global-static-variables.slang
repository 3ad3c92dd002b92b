// A static (thread-private) global variable written by one function and read by another in the same thread.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

static int gAccumulator;

void accumulate(int v) { gAccumulator += v; }

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    gAccumulator = int(dispatchThreadID.x);
    for (int k = 1; k <= 3; ++k) accumulate(k * 10);
    outputBuffer[dispatchThreadID.x] = gAccumulator;
}
