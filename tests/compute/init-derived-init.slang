// Initialization of a derived struct: its base's __init() runs implicitly (C++ style, also for a derived
// struct with no constructor of its own); without constructors, an initializer list or memberwise call
// gives the base's members first.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct MyType_Base {
    int myVal1;
    __init() { myVal1 = 22; }
};

struct MyType1 : MyType_Base {
    int myVal2;
    __init() { myVal2 = 15; }
};

struct MyType2 : MyType_Base {};

struct P { int a; int b = 4; };
struct Q : P { int c = 6; };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    MyType1 a;
    MyType2 b;
    outputBuffer[0] = a.myVal1;
    outputBuffer[1] = a.myVal2;
    outputBuffer[2] = b.myVal1;
    Q q = { 1, 2, 3 };
    outputBuffer[3] = q.a * 100 + q.b * 10 + q.c;
    Q r = { 7 };
    outputBuffer[4] = r.a * 100 + r.b * 10 + r.c;
    Q s = Q(8, 9);
    outputBuffer[5] = s.a * 100 + s.b * 10 + s.c;
    Q t;
    outputBuffer[6] = t.b * 10 + t.c;
    MyType2 u = {};
    outputBuffer[7] = u.myVal1;
}
