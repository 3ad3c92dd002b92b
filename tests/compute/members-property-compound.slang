// Compound assignment, ++ and -- through a property: the setter gets the getter's value combined.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Counter {
    int raw;
    int writes;
    property int value {
        get { return raw * 2; }
        set { raw = newValue / 2; writes++; }
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Counter c;
    c.raw = 5;
    c.writes = 0;
    c.value += 6;    // raw = (10 + 6) / 2 = 8
    outputBuffer[0] = c.raw;
    c.value *= 3;    // raw = 48 / 2 = 24
    outputBuffer[1] = c.raw;
    c.value++;       // raw = 49 / 2 = 24
    outputBuffer[2] = c.raw;
    ++c.value;       // 24
    c.value -= 10;   // raw = 38 / 2 = 19
    outputBuffer[3] = c.raw;
    for (int i = 0; i < 3; c.value--, i++) {}
    outputBuffer[4] = c.raw;
    outputBuffer[5] = c.writes;
}
