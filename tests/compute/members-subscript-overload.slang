// Subscripts overloaded on their index types: the best conversion wins, as for calls.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Table {
    int base;
    __subscript(int i) -> int { get { return base + i; } }
    __subscript(float f) -> int { get { return base * 1000 + int(f * 10.0); } }
    __subscript(int2 p) -> int { get { return p.x * p.y; } }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Table t;
    t.base = 3;
    outputBuffer[0] = t[4];
    outputBuffer[1] = t[2.5];
    outputBuffer[2] = t[int2(6, 7)];
    int2 q = int2(3, 5);
    outputBuffer[3] = t[q.y] + t[q];
}
