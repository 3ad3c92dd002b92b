// Explicit generic arguments on a resource method other than the typed byte-address Load/Store.
StructuredBuffer<int> input;
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain() {
    outputBuffer[0] = input.Load<int>(0);
}
