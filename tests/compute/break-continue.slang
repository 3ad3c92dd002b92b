// break and continue in nested loops: each affects only its own loop.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int oddSum = 0;
    for (int i = 0; i < 10; ++i) {
        if (i % 2 == 0) continue;
        oddSum += i;
    }
    outputBuffer[0] = oddSum;
    int firstOver = -1;
    for (int j = 0; j < 100; ++j) {
        if (j * j > 50) { firstOver = j; break; }
    }
    outputBuffer[1] = firstOver;
    int pairs = 0;
    for (int a = 0; a < 5; ++a) {
        for (int b = 0; b < 5; ++b) {
            if (b > a) break;
            if (b == 1) continue;
            pairs++;
        }
    }
    outputBuffer[2] = pairs;
    int w = 0;
    int visits = 0;
    while (true) {
        w++;
        if (w == 3) continue;
        visits += w;
        if (w >= 6) break;
    }
    outputBuffer[3] = visits;
}
