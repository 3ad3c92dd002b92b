// Static constants of generic structs, one per application: from an interface requirement of the parameter
// (`T.value + 1`), from a generic value parameter (`N * 3`), named qualified and inside the struct's methods.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IMyValue { static const int value; };
struct Two : IMyValue { static const int value = 2; };
struct Seven : IMyValue { static const int value = 7; };

struct PlusOne<T : IMyValue> {
    static const int value = T.value + 1;
    int twice() { return value * 2; }
};
struct Scaled<let N : int> { static const int value = N * 3; };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = PlusOne<Two>.value * 10 + PlusOne<Seven>.value;
    outputBuffer[1] = Scaled<2>.value * 100 + Scaled<5>.value;
    PlusOne<Seven> p;
    outputBuffer[2] = p.twice();
}
