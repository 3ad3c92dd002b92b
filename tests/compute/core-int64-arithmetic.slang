// int64_t arithmetic beyond 32 bits: products, division, remainder (sign of the dividend), shifts, comparisons.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int64_t a = 3000000000ll;
    int64_t b = -7ll;
    int64_t p = a * 5;
    outputBuffer[0] = uint(p);
    outputBuffer[1] = uint(p >> 32);
    outputBuffer[2] = uint(p / b);
    outputBuffer[3] = uint(p % 1000000007ll);
    outputBuffer[4] = uint((-p) % 1000000007ll);
    outputBuffer[5] = uint((a << 3) >> 33);
    outputBuffer[6] = (p > a && b < 0) ? 1u : 0u;
    outputBuffer[7] = uint(-b * 6);
}
