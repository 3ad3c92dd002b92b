// 64-bit buffer atomics (InterlockedAdd, InterlockedMax with the original value, InterlockedCompareExchange)
// through GL_EXT_shader_atomic_int64 on Vulkan; OpenGL has only vendor extensions for them: a located error.
//FACET-UNSUPPORTED-ON: gl-egl,gl-osmesa: 64-bit atomics
//TEST_INPUT:ubuffer(data=[1 0 5 0 7 0 0 0], stride=8):out,name=outputBuffer
RWStructuredBuffer<uint64_t> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    InterlockedAdd(outputBuffer[0], 0x100000000ull);
    uint64_t original;
    InterlockedMax(outputBuffer[1], uint64_t(dispatchThreadID.x) << 33, original);
    if (dispatchThreadID.x == 2) {
        uint64_t seen;
        InterlockedCompareExchange(outputBuffer[2], 7ull, 0x300000009ull, seen);
        outputBuffer[3] = seen + 1;
    }
}
