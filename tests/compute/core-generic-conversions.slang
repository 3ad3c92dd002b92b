// T(x) converts a number to a generic T : IArithmetic (Slang's __init(int) and the builtin conversions); float(t)
// and int(t) convert a T : __BuiltinArithmeticType back. Casts (T)x do the same.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

T fromInt<T : IArithmetic>(int x) { return T(x) + T(1); }
T fromFloat<T : IArithmetic>(float x) { return T(x); }
float toFloat<T : __BuiltinArithmeticType>(T x) { return float(x) * 0.5; }
T castTwice<T : IArithmetic>(int x) { return (T)x * (T)2; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = fromInt<int>(41);
    outputBuffer[1] = int(fromInt<float>(2) * 10);
    outputBuffer[2] = fromFloat<int>(3.75);
    outputBuffer[3] = fromFloat<int>(-3.75);
    outputBuffer[4] = int(toFloat(9) * 10);
    outputBuffer[5] = int(toFloat(7u) * 10);
    outputBuffer[6] = castTwice<int>(-21);
    outputBuffer[7] = int(fromInt<float3>(4).z);
}
