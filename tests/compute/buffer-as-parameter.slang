// Buffers passed to functions as parameters (read-only and read-write).
//TEST_INPUT:ubuffer(data=[5 6 7 8], stride=4):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<int> inputBuffer;
RWStructuredBuffer<int> outputBuffer;

int readTwice(StructuredBuffer<int> source, uint i) { return source[i] + source[(i + 1) % 4]; }

void store(RWStructuredBuffer<int> target, uint i, int value) { target[i] = value; }

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    store(outputBuffer, i, readTwice(inputBuffer, i));
}
