// Attribute lists on globals and functions: Vulkan's `[[vk::binding(b, s)]]` (kept as what it says on Vulkan;
// facet-run binds by name), several attributes in one `[[...]]`, `[unroll]` / `[loop]` on statements,
// `[ForceInline]` and `[noinline]`-style function attributes, and the HLSL `register` form beside them.
//TEST_INPUT:ubuffer(data=[3 4 5 6], stride=4):name=inputs
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
[[vk::binding(1, 0)]]
StructuredBuffer<int> inputs : register(t0);
[[vk::binding(0, 0)]] RWStructuredBuffer<int> outputBuffer;

[ForceInline]
int square(int x) { return x * x; }

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    int acc = 0;
    [unroll]
    for (int k = 0; k < 3; ++k) acc += square(inputs[i]) + k;
    [loop] while (acc > 200) acc -= 100;
    outputBuffer[i] = acc;
}
