// GetDimensions on structured buffers reports the element count and the stride.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=8):name=pairs
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<uint> inputBuffer;
StructuredBuffer<uint2> pairs;
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint count, stride;
    inputBuffer.GetDimensions(count, stride);
    outputBuffer[0] = count;
    outputBuffer[1] = stride;
    pairs.GetDimensions(count, stride);
    outputBuffer[2] = count;
    outputBuffer[3] = stride;
}
