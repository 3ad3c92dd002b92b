// A field whose type has a no-argument __init is initialized by it: in `Outer o;`, `Outer o = {}`, `Outer()`,
// and before Outer's own constructor body runs.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Inner {
    int x;
    __init() { x = 5; }
};

struct Outer {
    Inner i;
    int y = 3;
};

struct Owner {
    Inner first;
    Inner second;
    int z;
    __init(int v) { z = v + first.x; second.x += 1; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Outer a;
    Outer b = {};
    Outer c = Outer();
    Owner d = Owner(10);
    outputBuffer[0] = a.i.x * 10 + a.y;
    outputBuffer[1] = b.i.x * 10 + b.y;
    outputBuffer[2] = c.i.x * 10 + c.y;
    outputBuffer[3] = d.first.x;
    outputBuffer[4] = d.second.x;
    outputBuffer[5] = d.z;
}
