// Vectors of 64-bit integers (int64_t2, uint64_t4) elementwise, with the sized vector names.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int64_t2 a = int64_t2(5000000000ll, -5);
    int64_t2 b = a * 3 + int64_t2(1, 1);
    outputBuffer[0] = uint(b.x);
    outputBuffer[1] = uint(b.x >> 32);
    outputBuffer[2] = uint(b.y);
    uint64_t4 c = uint64_t4(1, 2, 3, 4) << 40;
    outputBuffer[3] = uint(c.x >> 32);
    outputBuffer[4] = uint(c.y >> 32);
    outputBuffer[5] = uint(c.z >> 32);
    outputBuffer[6] = uint(dot(float2(b), float2(0, 1)) + 100);
    outputBuffer[7] = uint(a.x / 1000000);
}
