// IFloat specialized with float vectors: T(x) splats, the float intrinsics and operators are elementwise.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

T normalizeSum<T : IFloat>(T a, T b) { return sqrt(a * a + b * b) / T(5); }
T smooth<T : IFloat>(T x) { return x * x * (T(3) - T(2) * x); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float4 v = normalizeSum(float4(3, 6, 9, 0), float4(4, 8, 12, 5));
    outputBuffer[0] = int(v.x);
    outputBuffer[1] = int(v.y);
    outputBuffer[2] = int(v.z);
    outputBuffer[3] = int(v.w);
    float3 s = smooth(float3(0, 0.5, 1));
    outputBuffer[4] = int(s.x * 1000);
    outputBuffer[5] = int(s.y * 1000);
    outputBuffer[6] = int(s.z * 1000);
    outputBuffer[7] = int(smooth(0.25) * 1024);
}
