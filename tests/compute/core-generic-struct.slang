// A generic struct over T : IArithmetic, its methods using T's operators and conversions.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Accumulator<T : IArithmetic> {
    T total;
    T count;
    [mutating] void add(T x) { total = total + x; count = count + T(1); }
    T mean() { return total / count; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Accumulator<int> a;
    a.total = 0;
    a.count = 0;
    a.add(10);
    a.add(21);
    a.add(-4);
    outputBuffer[0] = a.total;
    outputBuffer[1] = a.count;
    outputBuffer[2] = a.mean();
    Accumulator<float> f;
    f.total = 0;
    f.count = 0;
    f.add(1.5);
    f.add(2.5);
    outputBuffer[3] = int(f.mean() * 100);
    outputBuffer[4] = int(f.total * 2);
    Accumulator<float2> v;
    v.total = float2(0, 0);
    v.count = float2(0, 0);
    v.add(float2(2, 8));
    v.add(float2(4, 0));
    outputBuffer[5] = int(v.mean().x);
    outputBuffer[6] = int(v.mean().y);
    outputBuffer[7] = int(v.count.y);
}
