// A generic struct with a field of its parameter type and methods using the bound's requirements.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IAddable {
    This add(This other);
    int total();
};
struct Num : IAddable {
    int v;
    Num add(Num other) { Num r; r.v = v + other.v; return r; }
    int total() { return v; }
};
struct Vec2 : IAddable {
    int x, y;
    Vec2 add(Vec2 o) { Vec2 r; r.x = x + o.x; r.y = y + o.y; return r; }
    int total() { return x + y; }
};

struct Accumulator<T : IAddable> {
    T sum;
    int count;
    [mutating] void push(T value) {
        sum = sum.add(value);
        count++;
    }
    int result() { return sum.total() * 100 + count; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Accumulator<Num> a;
    a.sum.v = 0;
    a.count = 0;
    for (int i = 1; i <= 4; ++i) {
        Num n = { i };
        a.push(n);
    }
    Accumulator<Vec2> b;
    b.sum.x = 1; b.sum.y = 1;
    b.count = 0;
    Vec2 step = { 2, 3 };
    b.push(step);
    b.push(step);
    outputBuffer[0] = a.result();
    outputBuffer[1] = b.result();
    outputBuffer[2] = a.sum.v;
    outputBuffer[3] = b.sum.y;
}
