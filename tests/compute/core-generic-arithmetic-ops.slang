// Every IArithmetic operator on a generic T: + - * / % and unary minus, for int (truncating division) and float.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

T combine<T : IArithmetic>(T a, T b) { return (a + b) * (a - b) / b + a % b; }
T negate<T : IArithmetic>(T a) { return -a; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = combine(17, 5);
    outputBuffer[1] = combine(-17, 5);
    outputBuffer[2] = int(combine(7.5, 2.5) * 4);
    outputBuffer[3] = negate(42);
    outputBuffer[4] = int(negate(-2.5) * 2);
    outputBuffer[5] = int(combine(100u, 7u));
    outputBuffer[6] = combine(9, -4);
    outputBuffer[7] = int(negate(float2(1, -3)).y);
}
