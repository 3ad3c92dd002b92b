// IRangedValue of the 64-bit types and double: int64_t.minValue, uint64_t.maxValue, double.maxValue.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

T top<T : IRangedValue>() { return T.maxValue; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint64_t u = top<uint64_t>();
    int64_t lo = int64_t.minValue;
    outputBuffer[0] = uint(u);
    outputBuffer[1] = uint(u >> 32);
    outputBuffer[2] = uint(lo >> 32);
    outputBuffer[3] = uint(lo);
    outputBuffer[4] = uint(top<int64_t>() >> 32);
    outputBuffer[5] = double.maxValue > 1.0e308l ? 1u : 0u;
    outputBuffer[6] = -double.maxValue == double.minValue ? 1u : 0u;
    outputBuffer[7] = asuint(float.maxValue);
}
