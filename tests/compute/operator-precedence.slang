// Operator precedence and associativity without parentheses.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int z = int(dispatchThreadID.x);
    outputBuffer[0] = 2 + 3 * 4 - z;
    outputBuffer[1] = 20 - 6 - 4;
    outputBuffer[2] = 64 / 4 / 2;
    outputBuffer[3] = 1 + 2 << 3;
    outputBuffer[4] = 6 & 3 | 8 ^ 12;
    outputBuffer[5] = 5 > 3 == 1 < 2 ? 7 + 1 : 9;
}
