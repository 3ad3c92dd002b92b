// if / else if / else chains, nested ifs, and an if without braces.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int classify(int v) {
    if (v < 2) {
        return 1;
    } else if (v < 4) {
        if (v == 2) return 20;
        else return 30;
    } else if (v == 4)
        return 4;
    else {
        int r = v * 100;
        if (v > 6) r += 1;
        return r;
    }
}

[numthreads(8, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[dispatchThreadID.x] = classify(int(dispatchThreadID.x));
}
