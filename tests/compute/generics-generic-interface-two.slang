// One struct conforming to a generic interface twice, IScale<int> and IScale<float>: each bound (a concrete
// argument, or a generic parameter that becomes one) picks its own witness.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IScale<T> {
    T scale(T x);
};
struct Both : IScale<int>, IScale<float> {
    int scale(int x) { return x * 3; }
    float scale(float x) { return x * 0.5; }
};

int scaleInt<C : IScale<int> >(C c, int x) { return c.scale(x); }
float scaleFloat<C : IScale<float> >(C c, float x) { return c.scale(x); }
T viaParam<T, C : IScale<T> >(C c, T x) { return c.scale(x); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Both b;
    outputBuffer[0] = scaleInt(b, 5);
    outputBuffer[1] = int(scaleFloat(b, 9.0) * 10.0);
    outputBuffer[2] = viaParam<int>(b, 7);
    outputBuffer[3] = int(viaParam<float>(b, 3.0) * 2.0);
}
