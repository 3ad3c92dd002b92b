// for loops: counting up and down, nested loops, a loop with two variables, an empty body.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int sum = 0;
    for (int i = 1; i <= 10; ++i) sum += i;
    outputBuffer[0] = sum;
    int down = 0;
    for (int j = 5; j > 0; j--) down = down * 10 + j;
    outputBuffer[1] = down;
    int grid = 0;
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x)
            grid += y * 4 + x;
    outputBuffer[2] = grid;
    int k = 0;
    for (; k < 7; k += 2) {}
    outputBuffer[3] = k;
}
