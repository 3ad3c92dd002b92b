// IInteger on a generic T: & | ^ << >> and ~ for int and uint (arithmetic shift for int, logical for uint).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

T mixBits<T : IInteger>(T a, T b) { return (a & b) | ((a ^ b) << T(4)); }
T shiftDown<T : IInteger>(T a) { return a >> T(3); }
T flip<T : IInteger>(T a) { return ~a; }
int ones<T : __BuiltinIntegerType>(T x) { return int(countbits(x)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = mixBits(12, 10);
    outputBuffer[1] = int(mixBits(0xF0u, 0x0Fu));
    outputBuffer[2] = shiftDown(-64);
    outputBuffer[3] = int(shiftDown(0x80000000u));
    outputBuffer[4] = flip(5);
    outputBuffer[5] = int(flip(0u));
    outputBuffer[6] = ones(255u);
    outputBuffer[7] = ones(-1);
}
