// transpose of a 2x3 matrix, and determinant of 2x2, 3x3 and 4x4 integer-valued matrices.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float2x3 m = float2x3(1, 2, 3, 4, 5, 6);
    float3x2 t = transpose(m);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 2; ++c)
            outputBuffer[r * 2 + c] = t[r][c];
    outputBuffer[6] = determinant(float2x2(3, 8, 4, 6));
    outputBuffer[7] = determinant(float3x3(2, 0, 1, 1, 3, 2, 1, 1, 2));
    outputBuffer[8] = determinant(float4x4(1, 0, 2, 0, 0, 1, 0, 3, 2, 0, 1, 0, 0, 0, 0, 2));
}
