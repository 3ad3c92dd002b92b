// Operators required by an interface (`This operator+(This other)`), met by the structs' instance operators
// and used on values of a generic parameter bounded by the interface.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IGroup {
    This operator+(This other);
    This operator-();
    bool operator==(This other);
    static This zero();
}

struct Mod7 : IGroup {
    int v;
    This operator+(This other) { This r; r.v = (v + other.v) % 7; return r; }
    This operator-() { This r; r.v = (7 - v) % 7; return r; }
    bool operator==(This other) { return v == other.v; }
    static This zero() { This r; r.v = 0; return r; }
};

struct Xor : IGroup {
    uint bits;
    This operator+(This other) { This r; r.bits = bits ^ other.bits; return r; }
    This operator-() { return this; }
    bool operator==(This other) { return bits == other.bits; }
    static This zero() { This r; r.bits = 0; return r; }
};

T sumOf<T : IGroup>(T a, T b, T c) { return a + b + c + T.zero(); }
int inverseWorks<T : IGroup>(T a) { return (a + -a) == T.zero() ? 1 : 0; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Mod7 a = { 5 };
    Mod7 b = { 4 };
    Mod7 c = { 6 };
    Xor x = { 12 };
    Xor y = { 10 };
    outputBuffer[0] = sumOf(a, b, c).v;
    outputBuffer[1] = int(sumOf(x, y, x).bits);
    outputBuffer[2] = inverseWorks(a) + inverseWorks(x) * 10;
    outputBuffer[3] = (-b).v;
}
