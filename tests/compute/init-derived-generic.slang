// Inheritance with generic structs: a struct deriving from an applied generic struct (`GE : GB<Three>`)
// converts to it; a generic struct deriving from one (`GD<T> : GB<T>`) has its fields and methods and
// converts to its base seen with its arguments (`GD<Three>` to `GB<Three>`); both inherit GB's conformance,
// with GB's method as the witness.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IVal { int get(); };
struct Three : IVal { int get() { return 3; } };

interface IScore { int score(); };

struct GB<T : IVal> : IScore {
    T t;
    int k;
    int val() { return t.get() + k; }
    int score() { return t.get() * 100 + k; }
};
struct GD<T : IVal> : GB<T> { int m; };
struct GE : GB<Three> { int m; };

int useBase(GB<Three> b) { return b.val() * 10; }
int rate<S : IScore>(S s) { return s.score(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    GE e;
    e.k = 4;
    e.m = 1;
    outputBuffer[0] = e.val() + e.k;
    outputBuffer[1] = useBase(e) + e.m;
    GD<Three> d;
    d.k = 2;
    d.m = 5;
    outputBuffer[2] = d.val() + d.m;
    outputBuffer[3] = useBase(d);
    outputBuffer[4] = rate(d);
    outputBuffer[5] = rate(e);
}
