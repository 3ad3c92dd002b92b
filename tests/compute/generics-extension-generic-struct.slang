// A generic extension of a generic struct, `extension<T : IFoo> Holder<T> : IBar`, and the prefix form
// `__generic<T : IFoo> extension Holder<T>`.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IFoo { int foo(); };
interface IBar { int bar(); };
struct Three : IFoo { int foo() { return 3; } };
struct Holder<T : IFoo> {
    T item;
    int base;
};

extension<T : IFoo> Holder<T> : IBar {
    int bar() { return item.foo() + base; }
};
__generic<T : IFoo>
extension Holder<T> {
    int twice() { return bar() * 2; }
};

int useBar<B : IBar>(B b) { return b.bar(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Holder<Three> h;
    h.base = 10;
    outputBuffer[0] = useBar(h);
    outputBuffer[1] = h.twice();
    outputBuffer[2] = h.bar();
}
