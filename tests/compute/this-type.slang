// `This` in an interface: methods taking and returning the conforming type, and a static factory.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IGroup {
    This combine(This other);
    This inverse();
    static This identity();
    int code();
};

struct Rotation : IGroup {
    int steps;  // modulo 4
    Rotation combine(Rotation other) { Rotation r; r.steps = (steps + other.steps) % 4; return r; }
    Rotation inverse() { Rotation r; r.steps = (4 - steps) % 4; return r; }
    static Rotation identity() { Rotation r; r.steps = 0; return r; }
    int code() { return steps; }
};

T power<T : IGroup>(T x, int n) {
    T acc = T.identity();
    for (int i = 0; i < n; ++i) acc = acc.combine(x);
    return acc;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Rotation r = { 1 };
    outputBuffer[0] = power(r, 3).code();
    outputBuffer[1] = power(r, 4).code();
    outputBuffer[2] = r.inverse().code();
    outputBuffer[3] = r.combine(r.inverse()).code();
}
