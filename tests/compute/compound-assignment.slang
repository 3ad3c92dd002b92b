// Every compound assignment operator on an int, in sequence.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int x = 10;
    x += 5;  outputBuffer[0] = x;
    x -= 3;  outputBuffer[1] = x;
    x *= 4;  outputBuffer[2] = x;
    x /= 5;  outputBuffer[3] = x;
    x %= 7;  outputBuffer[4] = x;
    x <<= 3; outputBuffer[5] = x;
    x >>= 1; outputBuffer[6] = x;
    x &= 6;  outputBuffer[7] = x;
    x |= 9;  outputBuffer[8] = x;
    x ^= 3;  outputBuffer[9] = x;
}
