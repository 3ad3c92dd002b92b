// Access control across modules: public struct, interface, enum and generic of module counter used from here;
// its private field and internal method only through its public methods; an extension here of its struct.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
import counter;

RWStructuredBuffer<int> outputBuffer;

struct Doubler : ICounter {
    int next(int x) { return x * 2; }
};

extension Counter {
    int thrice(int x) { return next(next(next(x))); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Doubler d;
    outputBuffer[0] = runTwice(Counter(3), 1);
    outputBuffer[1] = runTwice(d, 5);
    outputBuffer[2] = Counter(int(Speed.Fast)).thrice(0);
    outputBuffer[3] = Counter(2).viaHidden();
}
