// The object form of the directives: `set NAME = [out] ubuffer(...)`.
//TEST_INPUT: set inputBuffer = ubuffer(data=[3 1 4 1 5 9 2 6], stride=4)
//TEST_INPUT: set outputBuffer = out ubuffer(data=[0 0 0 0], stride=4)
StructuredBuffer<uint> inputBuffer;
RWStructuredBuffer<uint> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    outputBuffer[i] = max(inputBuffer[2 * i], inputBuffer[2 * i + 1]) * 10 + min(inputBuffer[2 * i], inputBuffer[2 * i + 1]);
}
