// A generic T : IArithmetic together with a generic array size: sums and maxima of T[N].
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

T total<T : IArithmetic, let N : int>(T values[N]) {
    T s = T(0);
    for (int i = 0; i < N; ++i) s = s + values[i];
    return s;
}
T largest<T : IComparable, let N : int>(T values[N]) {
    T m = values[0];
    for (int i = 1; i < N; ++i) if (values[i] > m) m = values[i];
    return m;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int a[4] = { 3, -1, 10, 4 };
    float b[3] = { 0.5, 0.25, 2.0 };
    outputBuffer[0] = total(a);
    outputBuffer[1] = int(total(b) * 4);
    outputBuffer[2] = largest(a);
    outputBuffer[3] = int(largest(b));
    uint c[2] = { 7u, 9u };
    outputBuffer[4] = int(total(c));
    outputBuffer[5] = int(largest(c));
    int d[1] = { -5 };
    outputBuffer[6] = total(d);
    outputBuffer[7] = largest(d);
}
