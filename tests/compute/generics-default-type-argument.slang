// Default generic arguments: a struct's type parameter and value parameter defaults, and a function's
// default type argument used when it is neither given nor inferable.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IUnit { static int scale(); };
struct Unit1 : IUnit { static int scale() { return 1; } };
struct Unit5 : IUnit { static int scale() { return 5; } };

struct Measure<U : IUnit = Unit5, let N : int = 2> {
    int raw[N];
    int total() {
        int s = 0;
        for (int i = 0; i < N; ++i) s += raw[i];
        return s * U.scale();
    }
};

int scaled<U : IUnit = Unit5>(int x) { return x * U.scale(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Measure m;
    m.raw[0] = 1;
    m.raw[1] = 2;
    Measure<Unit1, 3> k;
    k.raw[0] = 4; k.raw[1] = 5; k.raw[2] = 6;
    Measure<Unit1> j;
    j.raw[0] = 7; j.raw[1] = 8;
    outputBuffer[0] = m.total();
    outputBuffer[1] = k.total();
    outputBuffer[2] = j.total();
    outputBuffer[3] = scaled(3) * 10 + scaled<Unit1>(3);
}
