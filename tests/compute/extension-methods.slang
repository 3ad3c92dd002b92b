// An extension adds methods (one [mutating]) to an existing struct; they are called like the struct's own.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Interval {
    int lo;
    int hi;
};

extension Interval {
    int length() { return hi - lo; }
    bool contains(int v) { return v >= lo && v < hi; }
    [mutating] void grow(int by) { lo -= by; hi += by; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Interval i = { 3, 8 };
    outputBuffer[0] = i.length();
    outputBuffer[1] = (i.contains(3) ? 1 : 0) + (i.contains(8) ? 10 : 0);
    i.grow(2);
    outputBuffer[2] = i.lo * 100 + i.hi;
}
