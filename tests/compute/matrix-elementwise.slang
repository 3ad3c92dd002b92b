// Matrix `*` and `+` are component-wise in HLSL; m[r] is a row and m[r][c] one element.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float2x2 a = float2x2(1, 2, 3, 4);
    float2x2 b = float2x2(5, 6, 7, 8);
    float2x2 p = a * b;
    float2x2 s = a + b * 2;
    float2 row = a[1];
    outputBuffer[0] = p[0][0]; outputBuffer[1] = p[0][1]; outputBuffer[2] = p[1][0]; outputBuffer[3] = p[1][1];
    outputBuffer[4] = s[0][1]; outputBuffer[5] = s[1][0];
    outputBuffer[6] = row.x; outputBuffer[7] = row.y;
}
