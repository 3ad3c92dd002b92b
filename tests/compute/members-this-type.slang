// `This` inside a struct (the struct itself) and inside an interface (the conforming type).
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IMergeable {
    This merged(This other);
    static This identity();
}

struct Span : IMergeable {
    int lo;
    int hi;
    This merged(This other) {
        This r;
        r.lo = min(lo, other.lo);
        r.hi = max(hi, other.hi);
        return r;
    }
    static This identity() { This r; r.lo = 1000; r.hi = -1000; return r; }
    This shifted(int d) { return { lo + d, hi + d }; }
};

T mergeAll<T : IMergeable>(T a, T b, T c) {
    T acc = T.identity();
    acc = acc.merged(a);
    acc = acc.merged(b);
    return acc.merged(c);
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Span a = { 3, 5 };
    Span b = { -2, 1 };
    Span c = { 4, 9 };
    Span m = mergeAll(a, b, c);
    outputBuffer[0] = m.lo;
    outputBuffer[1] = m.hi;
    Span s = a.shifted(10);
    outputBuffer[2] = s.lo * 100 + s.hi;
    outputBuffer[3] = Span.identity().lo;
}
