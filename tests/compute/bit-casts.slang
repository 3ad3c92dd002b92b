// asfloat, asuint and asint reinterpret bits, both ways, on scalars and vectors.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = asuint(1.0);
    outputBuffer[1] = asuint(asfloat(0x40490FDBu) * 2.0);
    outputBuffer[2] = uint(asint(-2.0));
    outputBuffer[3] = asuint(asfloat(int(0x3F000000)) + 0.25);
    uint2 bits = asuint(float2(0.5, -4.0));
    outputBuffer[4] = bits.x ^ bits.y;
    float3 back = asfloat(uint3(0x3F800000u, 0x40000000u, 0x40400000u));
    outputBuffer[5] = uint(back.x + back.y + back.z);
}
