// Component-wise vector arithmetic and scalar broadcast on both sides of an operator.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float4 a = float4(1, 2, 3, 4);
    float4 b = float4(0.5, -1, 2, 8);
    float4 sum = a + b;
    float4 prod = a * b;
    float4 scaled = 2.0 * a - b / 2.0;
    for (int i = 0; i < 4; ++i) {
        outputBuffer[i] = sum[i];
        outputBuffer[4 + i] = prod[i];
        outputBuffer[8 + i] = scaled[i];
    }
}
