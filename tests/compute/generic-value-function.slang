// Generic value parameters on functions: inferred from an array argument's size and given explicitly.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int sumOf<let N : int>(int values[N]) {
    int s = 0;
    for (int i = 0; i < N; ++i) s += values[i];
    return s;
}

int triangle<let N : int>() {
    int t = 0;
    for (int i = 1; i <= N; ++i) t += i;
    return t;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int three[3] = { 1, 2, 3 };
    int five[5] = { 10, 20, 30, 40, 50 };
    outputBuffer[0] = sumOf(three);
    outputBuffer[1] = sumOf<5>(five);
    outputBuffer[2] = triangle<10>();
}
