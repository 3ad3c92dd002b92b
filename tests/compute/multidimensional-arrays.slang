// Arrays of arrays: [2][3] filled in nested loops, a row passed as a one-dimensional array.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int rowSum(int row[3]) { return row[0] + row[1] + row[2]; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int m[2][3];
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 3; ++c)
            m[r][c] = r * 10 + c;
    outputBuffer[0] = m[1][2];
    outputBuffer[1] = rowSum(m[0]);
    outputBuffer[2] = rowSum(m[1]);
    int init[2][2] = { { 1, 2 }, { 3, 4 } };
    outputBuffer[3] = init[1][0] * 10 + init[0][1];
}
