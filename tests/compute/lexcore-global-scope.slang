// A leading `::` names the global scope: `::f()` and `::NS::T` reach past a namespace's or a struct's own
// declaration of the same name.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int scale(int x) { return x * 100; }
static const int kBase = 9;

namespace Outer {
    struct T { int v; };
    namespace Inner { struct T { int w; }; }
    int scale(int x) { return x * 2; }
    static const int kBase = 1;
    int both(int x) { return scale(x) + ::scale(x) + kBase * 1000 + ::kBase * 10000; }
}

struct Counter {
    int n;
    int scale(int x) { return x + n; }
    int global(int x) { return ::scale(x) + scale(x); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    ::Outer::T t;
    t.v = 3;
    ::Outer::Inner::T u = { 4 };
    outputBuffer[0] = ::scale(t.v);
    outputBuffer[1] = Outer::both(2);
    Counter c;
    c.n = 5;
    outputBuffer[2] = c.global(1);
    outputBuffer[3] = ::Outer::scale(u.w);
    outputBuffer[4] = ::kBase;
    outputBuffer[5] = ::Outer::kBase + ::Outer::Inner::T(7).w;
}
