// while loops: a computed bound (Collatz steps) and a loop that never runs.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int n = int(dispatchThreadID.x) * 3 + 3;
    int steps = 0;
    while (n != 1) {
        n = (n % 2 == 0) ? n / 2 : 3 * n + 1;
        steps++;
    }
    while (steps > 1000) steps = 0;
    outputBuffer[dispatchThreadID.x] = steps;
}
