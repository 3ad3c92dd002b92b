// An __init whose parameters all have default values is the no-argument one: `S s;` and `{}` call it.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Range {
    int lo;
    int hi;
    __init(int l = 1, int h = 8) { lo = l; hi = h; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Range a;
    Range b = {};
    Range c = { 3 };
    Range d = Range(4, 5);
    outputBuffer[0] = a.lo * 10 + a.hi;
    outputBuffer[1] = b.lo * 10 + b.hi;
    outputBuffer[2] = c.lo * 10 + c.hi;
    outputBuffer[3] = d.lo * 10 + d.hi;
}
