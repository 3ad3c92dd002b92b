// Interface conjunction in bounds: `T : IA & IB` in a parameter list and in a where clause; both
// interfaces' requirements are usable.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IHasA { int a(); };
interface IHasB { int b(); };
struct Both : IHasA, IHasB {
    int v;
    int a() { return v; }
    int b() { return v * 10; }
};
struct Other : IHasB, IHasA {
    int a() { return 4; }
    int b() { return 5; }
};

int sum<T : IHasA & IHasB>(T t) { return t.a() + t.b(); }
int product<T>(T t) where T : IHasA & IHasB { return t.a() * t.b(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Both x;
    x.v = 3;
    Other o;
    outputBuffer[0] = sum(x);
    outputBuffer[1] = product(x);
    outputBuffer[2] = sum(o) * 100 + product(o);
}
