// `extension<T : IFoo> T { ... }` without a conformance adds methods to every IFoo type: called on concrete
// values, on a generic parameter, and from one another.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IFoo { int foo(); };
struct P : IFoo { int foo() { return 3; } };
struct Q : IFoo {
    int n;
    int foo() { return n; }
};

extension<T : IFoo> T {
    int squared() { return foo() * foo(); }
    int squaredPlus(int k) { return squared() + k; }
};

int generic<T : IFoo>(T t) { return t.squaredPlus(1); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    P p;
    Q q;
    q.n = 5;
    outputBuffer[0] = p.squared();
    outputBuffer[1] = q.squaredPlus(2);
    outputBuffer[2] = generic(q) * 100 + generic(p);
}
