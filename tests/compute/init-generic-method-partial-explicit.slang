// Regression: a generic method called with partially explicit generic arguments on a struct with an __init
// (it returned 0: the struct, declared `Counter c;`, was not initialized by its __init).
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IVal { int get(); };
struct Five : IVal { int get() { return 5; } };
struct Seven : IVal { int get() { return 7; } };

struct Counter {
    int n;
    __init() { n = 4; }
    __init(int v) { n = v; }
    int add<A : IVal, B : IVal>(B b) { A a; return n * 100 + a.get() * 10 + b.get(); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Five f;
    Counter c;
    outputBuffer[0] = c.add<Seven>(f);
    Counter d = Counter(2);
    outputBuffer[1] = d.add<Five>(f);
    outputBuffer[2] = Counter().add<Five, Five>(f);
    Counter e = { 3 };
    outputBuffer[3] = e.add<Seven, Seven>(Seven());
}
