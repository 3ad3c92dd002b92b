// Conversions between double, float, int64_t and int: truncation toward zero, exact 64-bit values.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    double d = 9007199254740993.0l;
    int64_t i = int64_t(d);
    outputBuffer[0] = uint(i);
    outputBuffer[1] = uint(i >> 32);
    outputBuffer[2] = uint(int(-2.75l) + 10);
    float f = float(1.0l / 3.0l);
    outputBuffer[3] = asuint(f);
    double back = double(int64_t(-123456789012ll));
    outputBuffer[4] = uint(int64_t(back) / 1000);
    outputBuffer[5] = uint(double(uint64_t(0x100000000ull)) / 65536.0l);
    outputBuffer[6] = uint(double(0.1f) * 10000000000.0l);
    outputBuffer[7] = uint(int64_t(1.0e15l) % 1000000007ll);
}
