// A [mutating] base method on a derived value changes its base part, and a derived value passes to an inout
// parameter of the base type.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Acc {
    int total;
    [mutating] void add(int v) { total += v; }
};

struct Named : Acc {
    int id;
    [mutating] void addTwice(int v) { add(v); add(v); }
};

void bump(inout Acc a) { a.total += 100; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Named n;
    n.total = 1;
    n.id = 50;
    n.add(2);
    outputBuffer[0] = n.total;
    n.addTwice(3);
    outputBuffer[1] = n.total;
    bump(n);
    outputBuffer[2] = n.total;
    outputBuffer[3] = n.id;
}
