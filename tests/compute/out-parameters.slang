// out parameters: a function returning two results through out, and a struct through out.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct MinMax { int lo; int hi; };

void divide(int n, int d, out int quotient, out int remainder) {
    quotient = n / d;
    remainder = n - quotient * d;
}

bool bounds(int a, int b, int c, out MinMax result) {
    result.lo = min(a, min(b, c));
    result.hi = max(a, max(b, c));
    return result.hi != result.lo;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int q, r;
    divide(47, 6, q, r);
    outputBuffer[0] = q;
    outputBuffer[1] = r;
    MinMax m;
    bool spread = bounds(4, -2, 9, m);
    outputBuffer[2] = m.lo;
    outputBuffer[3] = m.hi;
    outputBuffer[4] = spread ? 1 : 0;
}
