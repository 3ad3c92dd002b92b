// Local arrays indexed by a value known only at run time (the thread id), written and read in loops.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int squares[8];
    for (int i = 0; i < 8; ++i) squares[i] = i * i;
    uint t = dispatchThreadID.x;
    squares[t + 1] += 100;
    outputBuffer[t] = squares[t] + squares[t + 1] + squares[7 - t];
}
