// A property requirement read through interface-typed values chosen at run time (its getter is dispatched
// like a method), next to a method requirement.
//TEST_INPUT:ubuffer(data=[1 0 1], stride=4):name=kinds
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> kinds;
RWStructuredBuffer<int> outputBuffer;

interface ICount {
    property int count { get; }
    int twice();
};
struct A : ICount {
    int c;
    property int count { get { return c; } }
    int twice() { return c * 2; }
};
struct B : ICount {
    float f;
    property int count { get { return int(f) + 100; } }
    int twice() { return 7; }
};

ICount pick(int k, int i) {
    if (k == 0) { A a; a.c = 3 + i; return a; }
    B b;
    b.f = 5.0 * float(i);
    return b;
}

[numthreads(3, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = int(dispatchThreadID.x);
    ICount k = pick(kinds[i], i);
    outputBuffer[i] = k.count * 10 + k.twice();
}
