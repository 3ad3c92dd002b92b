// Generic math specialized with the 64-bit types: int64_t, uint64_t and double through IArithmetic.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

T muladd<T : IArithmetic>(T a, T b, T c) { return a * b + c; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int64_t x = muladd(int64_t(100000), int64_t(100000), int64_t(-1));
    outputBuffer[0] = uint(x);
    outputBuffer[1] = uint(x >> 32);
    uint64_t y = muladd(uint64_t(0x100000000ull), uint64_t(3), uint64_t(7));
    outputBuffer[2] = uint(y);
    outputBuffer[3] = uint(y >> 32);
    double d = muladd(1.0l / 4.0l, 8.0l, 0.5l);
    outputBuffer[4] = uint(d * 100);
    outputBuffer[5] = uint(int64_t.maxValue >> 40);
    outputBuffer[6] = uint(muladd(int64_t(-3), int64_t(3), int64_t(0)) + 100);
    outputBuffer[7] = uint(muladd(2.5l, 2.0l, 0.0l));
}
