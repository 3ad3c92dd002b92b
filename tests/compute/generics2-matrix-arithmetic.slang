// Matrices conform to IArithmetic (Slang's `extension matrix<T, R, C> : IFloat`): generic arithmetic on a
// float3x3 is elementwise, `*` included (HLSL's componentwise product, not the matrix product), and the
// requirement methods work on matrix values (lessThan and toFloat read element [0][0]).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

T add<T : IArithmetic>(T a, T b) { return a + b; }
T twice<T : IArithmetic>(T a) { return a.add(a); }
T prod<T : IArithmetic>(T a, T b) { return a * b; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float3x3 m = float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9);
    float3x3 n = float3x3(9, 8, 7, 6, 5, 4, 3, 2, 1);
    float3x3 r = add(m, n);
    outputBuffer[0] = int(r[1][2]);
    float3x3 p = prod(m, n);
    outputBuffer[1] = int(p[0][1]);
    outputBuffer[2] = int(p[2][0]);
    float2x2 t = twice(float2x2(1, 2, 3, 4));
    outputBuffer[3] = int(t[1][1]);
    outputBuffer[4] = int(m.sub(n)[0][0]);
    outputBuffer[5] = int(m.neg()[2][2]);
    outputBuffer[6] = m.lessThan(n) ? 1 : 0;
    outputBuffer[7] = int(m.mul(n)[1][1]);
    float2x3 q = add(float2x3(1, 1, 1, 1, 1, 1), float2x3(0, 1, 2, 3, 4, 5));
    outputBuffer[8] = int(q[1][2]);
    outputBuffer[9] = int(m.scale(2.0)[1][0]);
    outputBuffer[10] = int(m.toFloat());
}
