// __BuiltinArithmeticType and __BuiltinSignedArithmeticType: min, max, abs and the operators on scalar T.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

T spread<T : __BuiltinArithmeticType>(T a, T b) { return max(a, b) - min(a, b); }
T magnitude<T : __BuiltinSignedArithmeticType>(T a) { return abs(a); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = spread(3, -8);
    outputBuffer[1] = int(spread(10u, 4u));
    outputBuffer[2] = int(spread(0.25, 4.0) * 4);
    outputBuffer[3] = magnitude(-12);
    outputBuffer[4] = int(magnitude(-0.5) * 10);
    outputBuffer[5] = magnitude(12);
    outputBuffer[6] = spread(-5, -5);
    outputBuffer[7] = int(spread(int64_t(5000000000), int64_t(4999999990)));
}
