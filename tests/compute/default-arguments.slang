// Default argument values: omitted trailing arguments, some given, all given.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int combine(int a, int b = 10, int c = 100) { return a + b * 2 + c * 3; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = combine(1);
    outputBuffer[1] = combine(1, 2);
    outputBuffer[2] = combine(1, 2, 3);
    outputBuffer[3] = combine(combine(0, 0, 0), 0);
}
