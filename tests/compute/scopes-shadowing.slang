// Block scopes: an inner variable shadows an outer one only inside its block; loop variables are per loop.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int x = 1;
    int inner = 0;
    {
        int x = 50;
        inner = x;
        x += 1;
    }
    int total = 0;
    for (int i = 0; i < 3; ++i) total += i;
    for (int i = 10; i < 12; ++i) total += i;
    outputBuffer[0] = x;
    outputBuffer[1] = inner;
    outputBuffer[2] = total;
}
