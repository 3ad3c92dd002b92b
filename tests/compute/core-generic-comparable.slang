// IComparable on a generic T: the six comparisons, each giving one bool.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int compareAll<T : IComparable>(T a, T b) {
    return (a < b ? 1 : 0) | (a <= b ? 2 : 0) | (a > b ? 4 : 0) | (a >= b ? 8 : 0) | (a == b ? 16 : 0) | (a != b ? 32 : 0);
}
T largest<T : IComparable>(T a, T b, T c) {
    T m = a;
    if (b > m) m = b;
    if (c > m) m = c;
    return m;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = compareAll(1, 2);
    outputBuffer[1] = compareAll(2, 2);
    outputBuffer[2] = compareAll(3.5, -1.0);
    outputBuffer[3] = compareAll(4294967295u, 1u);
    outputBuffer[4] = largest(3, 9, -2);
    outputBuffer[5] = int(largest(0.5, -8.0, 0.25) * 4);
    outputBuffer[6] = compareAll(true, false);
    outputBuffer[7] = int(largest(7u, 70u, 700u));
}
