// A generic struct with an __init and field defaults: `Box<T> b;` runs the __init, defaults that do not
// depend on T apply outside the struct's methods as well as inside its constructors.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IVal { int get(); };
struct Three : IVal { int get() { return 3; } };

struct Box<T : IVal> {
    T inner;
    int scale = 10;
    int offset;
    __init() { offset = 1; }
    __init(int o) { offset = o; }
    int value() { return inner.get() * scale + offset; }
};

struct Pair<T : IVal> {
    T item;
    int count = 4;
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Box<Three> a;
    Box<Three> b = Box<Three>(5);
    Pair<Three> p = {};
    Pair<Three> q;
    outputBuffer[0] = a.value();
    outputBuffer[1] = b.value();
    outputBuffer[2] = p.count + p.item.get();
    outputBuffer[3] = q.count;
}
