// InterlockedMin and InterlockedMax on signed and unsigned buffer elements.
//TEST_INPUT:ubuffer(data=[1000 -1000 4294967295 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;
//TEST_INPUT:ubuffer(data=[4294967295 0], stride=4):out,name=unsignedBuffer
RWStructuredBuffer<uint> unsignedBuffer;

[numthreads(8, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int v = int(dispatchThreadID.x) * 7 - 20;
    InterlockedMin(outputBuffer[0], v);
    InterlockedMax(outputBuffer[1], v);
    InterlockedMin(outputBuffer[2], v);
    InterlockedMax(outputBuffer[3], v);
    uint u = dispatchThreadID.x * 3 + 5;
    InterlockedMin(unsignedBuffer[0], u);
    InterlockedMax(unsignedBuffer[1], u);
}
