// A blanket extension `extension<T : IFoo> T : IBar`: every type conforming to IFoo gets IBar, usable as a
// bound, and its methods call IFoo's requirements on `this`.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IFoo { int foo(); };
interface IBar { int bar(); };

struct X : IFoo { int foo() { return 4; } };
struct Y : IFoo {
    int v;
    int foo() { return v; }
};

extension<T : IFoo> T : IBar {
    int bar() { return this.foo() * 10 + foo(); }
};

int useBar<U : IBar>(U u) { return u.bar(); }
int useFoo<U : IFoo>(U u) { return useBar(u) + 1; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    X x;
    Y y;
    y.v = 7;
    outputBuffer[0] = useBar(x);
    outputBuffer[1] = useBar(y);
    outputBuffer[2] = useFoo(y);
    outputBuffer[3] = x.bar();
}
