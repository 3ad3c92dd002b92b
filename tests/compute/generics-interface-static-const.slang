// `static const int value;` as an interface requirement, read through a bound (`T.value`) in a generic
// function and in a generic struct's method.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IMyValue {
    static const int value;
};
struct Two : IMyValue { static const int value = 2; };
struct Seven : IMyValue { static const int value = 7; };

int scaled<T : IMyValue>(int x) { return x * T.value; }

struct PlusOne<T : IMyValue> {
    int get() { return T.value + 1; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = scaled<Two>(10);
    outputBuffer[1] = scaled<Seven>(3);
    PlusOne<Seven> a;
    PlusOne<Two> b;
    outputBuffer[2] = a.get() * 10 + b.get();
}
