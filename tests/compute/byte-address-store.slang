// RWByteAddressBuffer Store, Store2, Store3, Store4 at byte offsets, and a Load of what was stored.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWByteAddressBuffer outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint base = dispatchThreadID.x;
    outputBuffer.Store(base, 0x11u);
    outputBuffer.Store2(base + 4, uint2(0x21u, 0x22u));
    outputBuffer.Store3(base + 12, uint3(0x31u, 0x32u, 0x33u));
    outputBuffer.Store4(base + 24, uint4(0x41u, 0x42u, 0x43u, 0x44u));
    outputBuffer.Store(base + 40, outputBuffer.Load(base + 16) + 0x100u);
    outputBuffer.Store(base + 44, asuint(1.5));
}
