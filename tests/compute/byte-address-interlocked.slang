// RWByteAddressBuffer InterlockedAdd at a byte offset, from every thread, with the original value returned.
//TEST_INPUT:ubuffer(data=[0 0 100 0], stride=4):out,name=outputBuffer
RWByteAddressBuffer outputBuffer;

[numthreads(8, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer.InterlockedAdd(0, 1);
    uint original;
    outputBuffer.InterlockedAdd(8, dispatchThreadID.x, original);
    if (original >= 100) outputBuffer.InterlockedAdd(12, 1);
}
