// One struct conforming to a generic interface twice, IConvert<int> and IConvert<float>: each bound picks its
// own witness.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IConvert<T> {
    T convert(int x);
};
struct Both : IConvert<int>, IConvert<float> {
    int convert(int x) { return x * 3; }
    float convert(int x) { return float(x) * 0.5; }
};

int asInt<C : IConvert<int> >(C c, int x) { return c.convert(x); }
float asFloat<C : IConvert<float> >(C c, int x) { return c.convert(x); }
T viaParam<T, C : IConvert<T> >(C c, int x) { return c.convert(x); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Both b;
    outputBuffer[0] = asInt(b, 5);
    outputBuffer[1] = int(asFloat(b, 9) * 10.0);
    outputBuffer[2] = viaParam<int>(b, 7);
    outputBuffer[3] = int(viaParam<float>(b, 3) * 2.0);
}
