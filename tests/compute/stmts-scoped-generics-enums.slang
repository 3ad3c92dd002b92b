// Namespaces holding generic structs (`G::Box<int>`, `G.Box<float>`), generic functions with explicit arguments,
// scoped enums, interfaces and generic functions over them; enums nested in a struct (unscoped cases are members
// of the struct: `Outer::M2`), and [UnscopedEnum].
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;
namespace G {
    struct Box<T> { T v; };
    int twice<let N : int>(int x) { return x * N; }
    enum class Kind { A = 3, B };
    interface IShape { int sides(); };
    struct Tri : IShape { int sides() { return 3; } };
    int count<S : IShape>(S s) { return s.sides(); }
}
struct Outer {
    enum Mode { M0, M1, M2 };
    static const int kK = 4;
    struct Inner { int x; };
};
[UnscopedEnum] enum Loose { LA = 7, LB };
[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    G::Box<int> b; b.v = 5;
    outputBuffer[0] = b.v;
    outputBuffer[1] = G::twice<2>(4) + G::twice<3>(1);
    outputBuffer[2] = int(G::Kind::B) + int(G.Kind.A);
    G::Tri t;
    outputBuffer[3] = G::count(t);
    Outer::Mode m = Outer::M2;
    outputBuffer[4] = int(m) + int(Outer::Mode::M1) + Outer::kK;
    Outer::Inner inn; inn.x = 9;
    outputBuffer[5] = inn.x;
    outputBuffer[6] = int(LB) + int(Loose::LA);
    G.Box<float> bf = { 1.5 };
    outputBuffer[7] = int(bf.v * 2);
}
