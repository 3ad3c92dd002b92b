// Generic value parameters inferred from a matrix argument (`matrix<float, R, C>`): rows and columns.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int shape<let R : int, let C : int>(matrix<float, R, C> m) { return R * 10 + C; }

float trace<let N : int>(matrix<float, N, N> m) {
    float t = 0;
    for (int i = 0; i < N; ++i) t += m[i][i];
    return t;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float2x3 a = float2x3(1, 2, 3, 4, 5, 6);
    float3x3 b = float3x3(1, 0, 0, 0, 2, 0, 0, 0, 3);
    outputBuffer[0] = shape(a);
    outputBuffer[1] = shape(b) * 100 + shape(float4x2(0, 0, 0, 0, 0, 0, 0, 0));
    outputBuffer[2] = int(trace(b)) * 10 + int(trace(float2x2(5, 9, 9, 7)));
}
