// Bitwise and, or, xor and not on uints and ints.
//TEST_INPUT:ubuffer(data=[0xF0F0 0x0FF0], stride=4):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<uint> inputBuffer;
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint a = inputBuffer[0];
    uint b = inputBuffer[1];
    outputBuffer[0] = a & b;
    outputBuffer[1] = a | b;
    outputBuffer[2] = a ^ b;
    outputBuffer[3] = ~a;
    int n = -1;
    outputBuffer[4] = uint(n ^ 0x0F) & 0xFFu;
}
