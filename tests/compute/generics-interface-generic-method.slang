// A generic method as an interface requirement (`int apply<U : IScale>(U u, int x)`), implemented by two
// types and called through a bound with inferred and with explicit generic arguments.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IScale { int factor(); };
struct Two : IScale { int factor() { return 2; } };
struct Three : IScale { int factor() { return 3; } };

interface IOp {
    int apply<U : IScale>(U u, int x);
};
struct AddOp : IOp {
    int base;
    int apply<U : IScale>(U u, int x) { return base + u.factor() * x; }
};
struct MulOp : IOp {
    int apply<V : IScale>(V v, int x) { return v.factor() * x * 10; }
};

int use<O : IOp>(O op, int x) {
    Two two;
    Three three;
    return op.apply(two, x) * 100 + op.apply<Three>(three, x);
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    AddOp a;
    a.base = 1;
    MulOp m;
    outputBuffer[0] = use(a, 2);
    outputBuffer[1] = use(m, 1);
    Three t;
    outputBuffer[2] = a.apply<Three>(t, 5);
    outputBuffer[3] = m.apply(t, 2);
}
