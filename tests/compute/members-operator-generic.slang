// Operator overloads of generic structs: generic free operators (their parameters inferred from the
// operands) and an instance operator of the generic struct, used with two element types.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Pair<T> {
    T a;
    T b;
    Pair<T> operator*(int turns) {
        Pair<T> r = this;
        for (int i = 0; i < turns; i++) r = ~r;
        return r;
    }
};

Pair<T> operator~<T>(Pair<T> p) {
    Pair<T> r;
    r.a = p.b;
    r.b = p.a;
    return r;
}

Pair<T> operator+<T>(Pair<T> x, Pair<T> y) {
    Pair<T> r;
    r.a = x.a;
    r.b = y.b;
    return r;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Pair<int> p = { 3, 4 };
    Pair<int> q = { 5, 6 };
    Pair<int> r = p + ~q;          // (3, 5)
    outputBuffer[0] = r.a * 10 + r.b;
    Pair<int> s = (p * 3) + q;     // (4, 6)
    outputBuffer[1] = s.a * 10 + s.b;
    Pair<float> f = { 0.5, 1.25 };
    Pair<float> g = ~f + f * 2;    // (1.25, 1.25)
    outputBuffer[2] = int(g.a * 4.0);
    outputBuffer[3] = int(g.b * 8.0);
    outputBuffer[4] = (p * 2).a;
}
