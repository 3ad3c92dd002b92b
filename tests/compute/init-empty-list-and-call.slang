// `S s = {}`, `S()` and `(S)0` for a struct without constructors: every member at its default (0 where none
// is given); `(S)0` of a struct with an `__init()` calls it.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Mixed {
    int a = 11;
    int b;
    float2 c = float2(1.5, 2.5);
    uint d;
};

struct WithInit {
    int v;
    __init() { v = 42; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Mixed m = {};
    Mixed n = Mixed();
    outputBuffer[0] = m.a;
    outputBuffer[1] = m.b;
    outputBuffer[2] = int(m.c.x * 2.0 + m.c.y * 20.0);
    outputBuffer[3] = int(m.d);
    outputBuffer[4] = n.a + n.b;
    Mixed o;
    outputBuffer[5] = o.a + int(o.c.y * 2.0);
    Mixed z = (Mixed)0;
    outputBuffer[6] = z.a + z.b;
    WithInit w = (WithInit)0;
    outputBuffer[7] = w.v;
}
