// NonUniformResourceIndex(i) is the index itself (a hint for descriptor indexing).
//TEST_INPUT:ubuffer(data=[5 6 7 8], stride=4):name=inputBuffer
StructuredBuffer<int> inputBuffer;
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    outputBuffer[i] = inputBuffer[NonUniformResourceIndex(3 - i)];
    outputBuffer[i + 4] = int(NonUniformResourceIndex(i * 2u));
}
