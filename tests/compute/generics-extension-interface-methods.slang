// `extension IFoo { ... }` adds methods to every conforming type: called on concrete values, through a bound,
// and calling the interface's requirements on `this`.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IFoo { int foo(); };
struct Six : IFoo { int foo() { return 6; } };
struct Var : IFoo {
    int v;
    int foo() { return v; }
};

extension IFoo {
    int doubled() { return foo() * 2; }
    int plus(int k) { return this.doubled() + k; }
};

int generic<T : IFoo>(T t) { return t.plus(100); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Six s;
    Var v;
    v.v = 4;
    outputBuffer[0] = s.doubled();
    outputBuffer[1] = v.plus(1);
    outputBuffer[2] = generic(s) * 1000 + generic(v);
}
