// Writing a matrix row and a single element, then reading rows through mul with basis vectors.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float3x3 m = float3x3(0, 0, 0, 0, 0, 0, 0, 0, 0);
    m[0] = float3(1, 2, 3);
    m[1][1] = 5;
    m[2].z = 9;
    m[2][0] = m[0][2] + 1;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            outputBuffer[r * 3 + c] = m[r][c];
}
