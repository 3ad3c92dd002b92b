// do-while runs its body at least once, even when the condition is false from the start.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = int(dispatchThreadID.x);
    int count = 0;
    int value = 1;
    do {
        value *= 2;
        count++;
    } while (count < i);
    outputBuffer[i] = value;
}
