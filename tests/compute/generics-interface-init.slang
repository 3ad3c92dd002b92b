// `__init` requirements: a generic function constructs its type parameter with `T(a, b)`, `T()`, and the
// declaration forms `T obj = T(...)` and `T obj;` (which runs the no-argument constructor).
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IPair {
    __init();
    __init(int a, int b);
    int combined();
};
struct Sum : IPair {
    int x, y;
    __init() { x = 1; y = 2; }
    __init(int a, int b) { x = a; y = b; }
    int combined() { return x + y; }
};
struct Digits : IPair {
    int x, y;
    __init() { x = 9; y = 9; }
    __init(int a, int b) { x = a; y = b; }
    int combined() { return x * 10 + y; }
};

int make<T : IPair>(int a, int b) {
    T made = T(a, b);
    T defaulted = T();
    return made.combined() * 100 + defaulted.combined();
}

int makeDeclared<T : IPair>() {
    T t;
    return t.combined();
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = make<Sum>(3, 4);
    outputBuffer[1] = make<Digits>(3, 4);
    outputBuffer[2] = makeDeclared<Sum>();
    outputBuffer[3] = makeDeclared<Digits>();
}
