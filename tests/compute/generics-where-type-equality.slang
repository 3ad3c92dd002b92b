// A type-equality constraint `where T.Value == int`: inside the function T.Value is int (arithmetic on it,
// passing it as an int), and the call checks it.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IBox {
    associatedtype Value;
    Value get();
};
struct IntBox : IBox {
    typealias Value = int;
    int v;
    int get() { return v; }
};
struct OtherIntBox : IBox {
    typedef int Value;
    int get() { return 40; }
};

int twice(int x) { return x * 2; }

int unbox<T>(T box) where T : IBox where T.Value == int {
    int v = box.get();
    T.Value w = v + 1;
    return twice(box.get()) + w;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    IntBox b;
    b.v = 5;
    OtherIntBox o;
    outputBuffer[0] = unbox(b);
    outputBuffer[1] = unbox<OtherIntBox>(o);
    outputBuffer[2] = unbox(b) + unbox(o);
}
