// A componentwise '?:' (a vector condition) whose branch is a vector of another size.
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain() {
    bool3 mask = bool3(true, false, true);
    int2 picked = mask ? int2(1, 2) : 0;
    outputBuffer[0] = picked.x;
}
