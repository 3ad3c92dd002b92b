// Static methods and constants of structs called as `T::f()` and `T.f()`, from outside and (unqualified)
// from the struct's own methods; static methods of a struct inside a namespace.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Counter {
    static const int kStep = 3;
    int value;
    static Counter make(int v) { Counter c; c.value = v; return c; }
    static int scale(int x) { return x * kStep; }
    int next() { return scale(value) + 1; }
};
namespace Tools {
    struct Math {
        static int square(int x) { return x * x; }
    };
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Counter c = Counter::make(4);
    outputBuffer[0] = c.value;
    outputBuffer[1] = Counter.scale(5);
    outputBuffer[2] = c.next();
    outputBuffer[3] = Tools::Math::square(6) + Tools.Math.square(1);
    outputBuffer[4] = Counter::kStep * 10 + Counter.make(2).next();
}
