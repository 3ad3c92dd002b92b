// Generic functions over core bounds calling each other (the bound passes through: IFloat implies IArithmetic),
// and a bound written as an interface conjunction.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

T square<T : IArithmetic>(T x) { return x * x; }
T sumOfSquares<T : IFloat>(T a, T b) { return square(a) + square(b); }
T middle<T : IArithmetic & IComparable>(T a, T b, T c) {
    if ((a <= b && b <= c) || (c <= b && b <= a)) return b;
    if ((b <= a && a <= c) || (c <= a && a <= b)) return a;
    return c;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = square(-9);
    outputBuffer[1] = int(sumOfSquares(1.5, 2.0) * 4);
    float3 v = sumOfSquares(float3(1, 2, 3), float3(1, 1, 1));
    outputBuffer[2] = int(v.x + v.y * 10 + v.z * 100);
    outputBuffer[3] = middle(5, 1, 3);
    outputBuffer[4] = middle(1, 5, 3);
    outputBuffer[5] = middle(3, 5, 1);
    outputBuffer[6] = int(middle(2.5, 0.5, 1.5) * 2);
    outputBuffer[7] = int(square(65536u) + 1u);
}
