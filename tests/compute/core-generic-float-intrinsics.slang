// The float intrinsics on a generic T : __BuiltinFloatingPointType (and on T : IFloat, vectors included).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

T hyp<T : __BuiltinFloatingPointType>(T a, T b) { return sqrt(a * a + b * b); }
T snap<T : __BuiltinFloatingPointType>(T x) { return floor(x) + frac(x) * T(0); }
T blend<T : IFloat>(T a, T b, T t) { return lerp(a, b, t); }
T clampAbs<T : __BuiltinFloatingPointType>(T x) { return clamp(abs(x), T(1), T(4)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = hyp(3.0, 4.0);
    outputBuffer[1] = snap(2.75);
    outputBuffer[2] = snap(-2.25);
    outputBuffer[3] = blend(2.0, 10.0, 0.25);
    float2 v = blend(float2(0, 4), float2(8, 0), float2(0.5, 0.75));
    outputBuffer[4] = v.x;
    outputBuffer[5] = v.y;
    outputBuffer[6] = clampAbs(-9.0);
    outputBuffer[7] = clampAbs(-2.5);
}
