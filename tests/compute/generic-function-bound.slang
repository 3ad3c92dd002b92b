// A generic function bounded by an interface, called with two conforming types (arguments inferred).
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IValue {
    int get();
};
struct Constant : IValue {
    int v;
    int get() { return v; }
};
struct Doubled : IValue {
    int v;
    int get() { return v * 2; }
};

int twiceOf<T : IValue>(T value) { return value.get() + value.get(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Constant c = { 5 };
    Doubled d = { 7 };
    outputBuffer[0] = twiceOf(c);
    outputBuffer[1] = twiceOf(d);
    outputBuffer[2] = twiceOf<Constant>(c) + twiceOf<Doubled>(d);
    outputBuffer[3] = c.get() * d.get();
}
