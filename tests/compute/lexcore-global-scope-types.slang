// `::` in type positions: global, local and parameter declarations of a type named from the global scope,
// with modifiers before it, a generic type, a static method, an enum case, and a cast before `::`.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

namespace NS {
    struct T { int v; static int make() { return 11; } };
    struct G<U> { U u; };
    enum class E { A, B, C };
}

static const ::NS::T kT = { 5 };

::NS::T doubled(in ::NS::T t) {
    ::NS::T r;
    r.v = t.v * 2;
    return r;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    ::NS::G<int> g;
    g.u = 3;
    const ::NS::T local = doubled(kT);
    outputBuffer[0] = local.v;
    outputBuffer[1] = ::NS::T::make();
    outputBuffer[2] = g.u;
    outputBuffer[3] = (int)::NS::E::C;
    outputBuffer[4] = ::NS::E::B == NS::E::B ? 1 : 0;
    outputBuffer[5] = doubled(doubled(local)).v;
}
