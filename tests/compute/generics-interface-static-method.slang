// Static method requirements called on a generic type parameter, with `This` in the signature, and from a
// generic struct's method through its parameter.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface ICounter {
    static This start(int at);
    static int step();
    int get();
};
struct ByOne : ICounter {
    int v;
    static ByOne start(int at) { ByOne b; b.v = at; return b; }
    static int step() { return 1; }
    int get() { return v; }
};
struct ByTen : ICounter {
    int v;
    static ByTen start(int at) { ByTen b; b.v = at * 10; return b; }
    static int step() { return 10; }
    int get() { return v; }
};

int run<C : ICounter>(int at, int steps) {
    C c = C.start(at);
    return c.get() + steps * C.step();
}

struct Runner<C : ICounter> {
    int go(int at) { return C.start(at).get() + C::step(); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = run<ByOne>(5, 3);
    outputBuffer[1] = run<ByTen>(5, 3);
    Runner<ByTen> r;
    outputBuffer[2] = r.go(2);
    outputBuffer[3] = ByOne.start(9).get();
}
