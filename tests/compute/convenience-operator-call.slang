// A member `operator()` called as `f(x)` and explicitly as `f.operator()(x)`, with the other member
// conveniences of the chapter: [mutating], [ForceInline], `namespace a.b` and `using a.b;`.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Scaler
{
    int factor;
    int operator()(int v) { return v * factor; }
    int operator()(int a, int b) { return a * factor + b; }
    [mutating] void grow(int by) { factor += by; }
};

namespace ns1.ns2
{
    [ForceInline] int offset(int x) { return x + 100; }
}

using ns1.ns2;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Scaler s;
    s.factor = 3;
    outputBuffer[0] = s(5);
    outputBuffer[1] = s.operator()(7);
    outputBuffer[2] = s.operator()(2, 9);
    s.grow(4);
    outputBuffer[3] = s.operator()(6) + s(1);
    outputBuffer[4] = offset(s.factor);
    outputBuffer[5] = ns1.ns2.offset(s.operator()(1, 1));
}
