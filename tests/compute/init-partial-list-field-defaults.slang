// Regression: the fields a partial initializer list leaves out take their default values (they used to be 0).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Defaults {
    int a;
    int b;
    int c;
    int d = 2;
};

struct MoreDefaults {
    int x = 3;
    int y = 4;
    float z = 1.5;
    uint w;
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Defaults s = { 7, 8, 9, };
    outputBuffer[0] = s.a;
    outputBuffer[1] = s.b;
    outputBuffer[2] = s.c;
    outputBuffer[3] = s.d;
    MoreDefaults m = { 10 };
    outputBuffer[4] = m.x;
    outputBuffer[5] = m.y;
    outputBuffer[6] = int(m.z * 2.0);
    outputBuffer[7] = int(m.w);
}
