// A `__subscript` with get and set (implicit newValue), read and assigned with one index.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Ring {
    int items[4];
    __subscript(int i) -> int {
        get { return items[i & 3]; }
        set { items[i & 3] = newValue; }
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Ring r;
    for (int i = 0; i < 4; i++) r[i] = i * 10;
    r[5] = 77;            // wraps to item 1
    outputBuffer[0] = r[0];
    outputBuffer[1] = r[1];
    outputBuffer[2] = r[6] + r[3];
    outputBuffer[3] = r.items[1];
    uint u = 3;
    outputBuffer[4] = r[u];
}
