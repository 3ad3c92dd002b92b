// Compound assignment, ++ and -- through a subscript's get and set.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Histogram {
    int bins[4];
    int sets;
    __subscript(uint i) -> int {
        get { return bins[i]; }
        set(int v) { bins[i] = v; sets += 1; }
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Histogram h;
    h.sets = 0;
    for (uint i = 0; i < 4; i++) h.bins[i] = int(i);
    h[1] += 10;
    h[2] *= 7;
    h[3]++;
    --h[0];
    uint k = 2;
    h[k] -= 4;
    outputBuffer[0] = h[0];
    outputBuffer[1] = h[1];
    outputBuffer[2] = h[2];
    outputBuffer[3] = h[3];
    outputBuffer[4] = h.sets;
}
