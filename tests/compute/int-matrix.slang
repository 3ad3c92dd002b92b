// Integer matrices (HLSL int2x2, uint3x3): construction, component-wise arithmetic, mul, element access.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int2x2 a = int2x2(1, 2, 3, 4);
    int2x2 b = a * 3 - int2x2(1, 1, 1, 1);
    int2 v = mul(a, int2(5, -1));
    outputBuffer[0] = b[0][0];
    outputBuffer[1] = b[1][1];
    outputBuffer[2] = v.x;
    outputBuffer[3] = v.y;
    uint3x3 u = uint3x3(1, 2, 3, 4, 5, 6, 7, 8, 9);
    outputBuffer[4] = int(u[2][1] * u[0][2]);
    outputBuffer[5] = a[1].x - a[0].y;
}
