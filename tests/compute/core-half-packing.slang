// f32tof16 and f16tof32 on scalars and vectors: the half bits in the low 16 bits of a uint, and back.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = f32tof16(1.0);
    outputBuffer[1] = f32tof16(-2.5);
    uint3 h = f32tof16(float3(0.5, 65504.0, 0.0));
    outputBuffer[2] = h.x;
    outputBuffer[3] = h.y;
    outputBuffer[4] = h.z;
    outputBuffer[5] = asuint(f16tof32(0x3C00u));
    float2 f = f16tof32(uint2(0x4200u, 0xC400u));
    outputBuffer[6] = asuint(f.x);
    outputBuffer[7] = asuint(f.y);
}
