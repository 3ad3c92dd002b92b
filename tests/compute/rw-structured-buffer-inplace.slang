// A RWStructuredBuffer read and written in place by each thread (the buffer is both input and output).
//TEST_INPUT:ubuffer(data=[10 20 30 40], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    outputBuffer[i] = outputBuffer[i] * 2 + int(i);
    outputBuffer[i] += 1;
}
