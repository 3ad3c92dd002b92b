// The core interfaces' requirement methods called inside generic code on a type parameter, specialized
// with scalars and vectors (a vector's lessThan compares the first elements, equals all of them).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

T combine<T : IArithmetic>(T a, T b) { return a.add(b).mul(a.sub(b)).div(b).add(b.neg()); }
bool before<T : IComparable>(T a, T b) { return a.lessThan(b); }
bool same<T : IComparable>(T a, T b) { return a.equals(b); }
int asInt<T : IInteger>(T v) { return v.toInt(); }
T scaled<T : IFloat>(T v) { return v.scale(3.0); }
T shifted<T : IInteger>(T v) { return v.shl(2).bitXor(v); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = combine(9, 3);
    outputBuffer[1] = int(combine(6.0, 2.0));
    float2 c = combine(float2(6, 9), float2(2, 3));
    outputBuffer[2] = int(c.x) * 100 + int(c.y);
    outputBuffer[3] = (before(1, 2) ? 1 : 0) | (before(2.0, 1.0) ? 2 : 0) |
                      (before(float3(1, 9, 9), float3(2, 0, 0)) ? 4 : 0) | (same(int2(1, 2), int2(1, 2)) ? 8 : 0) |
                      (same(int2(1, 2), int2(1, 3)) ? 16 : 0) | (same(5u, 5u) ? 32 : 0);
    outputBuffer[4] = asInt(3000000000u);
    outputBuffer[5] = asInt(int3(8, 1, 1));
    outputBuffer[6] = int(scaled(1.5) * 2);
    float3 f3 = scaled(float3(1, 2, 3));
    outputBuffer[7] = int(f3.z);
    outputBuffer[8] = shifted(5);
    uint2 s2 = shifted(uint2(1, 3));
    outputBuffer[9] = int(s2.y);
}
