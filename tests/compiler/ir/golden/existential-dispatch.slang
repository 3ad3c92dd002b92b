//FACETC-ARGS: -entry computeMain -stage compute
// An interface-typed value chosen at run time among three conformances: boxed as uint[1 + payload words]
// (word 0 the conformance ID), its requirement calls dispatched by a switch on the ID (LowerExistentials.cpp).
RWStructuredBuffer<int> outputBuffer;

interface IValue { int get(); [mutating] void add(int n); };
struct One : IValue { int get() { return 1; } [mutating] void add(int n) {} };
struct Int : IValue { int v; int get() { return v; } [mutating] void add(int n) { v += n; } };
struct Pair : IValue { float a; bool b; int get() { return b ? int(a) : 0; } [mutating] void add(int n) { a += float(n); } };

IValue make(int k) {
    if (k == 0) return One();
    if (k == 1) { Int i; i.v = 5; return i; }
    Pair p; p.a = 2.0; p.b = true;
    return p;
}

[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    IValue v = make(int(id.x) % 3);
    v.add(2);
    outputBuffer[id.x] = v.get() + ((v is Pair) ? 100 : 0);
}
