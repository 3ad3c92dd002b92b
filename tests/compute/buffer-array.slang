// An array of structured buffers: each element is its own binding, filled by `name=inputs[i]`.
//TEST_INPUT:ubuffer(data=[1 2 3 4], stride=4):name=inputs[0]
//TEST_INPUT:ubuffer(data=[10 20 30 40], stride=4):name=inputs[1]
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<int> inputs[2];
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    outputBuffer[i] = inputs[0][i] + inputs[1][3 - i];
}
