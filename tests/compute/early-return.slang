// Returning from inside loops and branches, and a void function returning early.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int firstMultiple(int start, int of) {
    for (int v = start; v < 1000; ++v) {
        if (v % of == 0) return v;
    }
    return -1;
}

void writeIfEven(int index, int value) {
    if (value % 2 != 0) return;
    outputBuffer[index] = value;
}

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = int(dispatchThreadID.x);
    outputBuffer[i] = 7;
    writeIfEven(i, firstMultiple(10 + i, 3));
}
