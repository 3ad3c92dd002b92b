// Overloaded __init: chosen by argument types and count (exact before converted), default arguments.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Value {
    int tag;
    int v;
    __init(int x) { tag = 1; v = x; }
    __init(float x) { tag = 2; v = int(x * 2.0); }
    __init(int x, int y, int z = 7) { tag = 3; v = x + y + z; }
    __init(uint2 p) { tag = 4; v = int(p.x * p.y); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Value a = Value(5);
    Value b = Value(2.5f);
    Value c = Value(1, 2);
    Value d = Value(1, 2, 3);
    Value e = Value(uint2(3, 4));
    outputBuffer[0] = a.tag * 100 + a.v;
    outputBuffer[1] = b.tag * 100 + b.v;
    outputBuffer[2] = c.tag * 100 + c.v;
    outputBuffer[3] = d.tag * 100 + d.v;
    outputBuffer[4] = e.tag * 100 + e.v;
    Value f = { 9, 1 };
    outputBuffer[5] = f.tag * 100 + f.v;
}
