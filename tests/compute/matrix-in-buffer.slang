// A RWStructuredBuffer<float2x2> (std430, row-major by default: two float2 rows, 16 bytes) read and written.
//TEST_INPUT:ubuffer(data=[1.0 2.0 3.0 4.0  0.5 0.0 0.0 2.0], stride=16):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=16):out,name=outputBuffer
StructuredBuffer<float2x2> inputBuffer;
RWStructuredBuffer<float2x2> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float2x2 a = inputBuffer[0];
    float2x2 b = inputBuffer[1];
    outputBuffer[0] = mul(a, b);
}
