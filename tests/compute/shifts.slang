// Shifts: left, arithmetic right on negative ints, logical right on uints, shift by a variable.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int s = int(dispatchThreadID.x) + 4;
    int n = -256;
    uint u = 0x80000000u;
    outputBuffer[0] = 3 << s;
    outputBuffer[1] = n >> s;
    outputBuffer[2] = int(u >> s);
    outputBuffer[3] = 1 << 31;
    outputBuffer[4] = (n << 2) >> 3;
    outputBuffer[5] = int((u >> 31) << 3);
}
