// Compound assignment on a generic T : IArithmetic (+=, *=, -=) in a loop, for int, float and int2.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

T sumPowers<T : IArithmetic>(T x, int n) {
    T sum = T(0);
    T p = T(1);
    for (int i = 0; i < n; ++i) {
        sum += p;
        p *= x;
    }
    sum -= T(1);
    return sum;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = sumPowers(2, 5);
    outputBuffer[1] = sumPowers(-3, 4);
    outputBuffer[2] = int(sumPowers(0.5, 4) * 8);
    int2 v = sumPowers(int2(1, 10), 3);
    outputBuffer[3] = v.x;
    outputBuffer[4] = v.y;
    outputBuffer[5] = int(sumPowers(3u, 3));
    outputBuffer[6] = sumPowers(7, 0);
    outputBuffer[7] = sumPowers(1, 8);
}
