// mul of two non-square matrices (2x3 times 3x2), read back element by element.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float2x3 a = float2x3(1, 2, 3,
                          4, 5, 6);
    float3x2 b = float3x2(7, 8,
                          9, 10,
                          11, 12);
    float2x2 c = mul(a, b);
    outputBuffer[0] = c[0][0];
    outputBuffer[1] = c[0][1];
    outputBuffer[2] = c[1][0];
    outputBuffer[3] = c[1][1];
}
