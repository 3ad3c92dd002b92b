// Vulkan attributes and GLSL-style layout qualifiers Slang accepts: `[[vk::binding(b, s)]]`, `layout(binding = b,
// set = s)`, a `[[vk::push_constant]]` cbuffer (a uniform block here; facet-run binds it by name), and
// `layout(row_major)` / `layout(column_major)` on cbuffer members, which change how the words read.
//TEST_INPUT:cbuffer(data=[2 3 0 0]):name=Push
//TEST_INPUT:cbuffer(data=[1.0 2.0 0.0 0.0 3.0 4.0 0.0 0.0 1.0 2.0 0.0 0.0 3.0 4.0 0.0 0.0]):name=Mats
//TEST_INPUT:ubuffer(data=[10 20 30 40], stride=4):name=inputs
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
[[vk::push_constant]] cbuffer Push { uint offset; uint scale; };
cbuffer Mats {
    layout(row_major) float2x2 r;
    layout(column_major) float2x2 c;
};
[[vk::binding(3, 0)]] StructuredBuffer<uint> inputs;
layout(binding = 4, set = 0) RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = inputs[offset] * scale;
    outputBuffer[1] = inputs[0] + offset;
    outputBuffer[2] = uint(r[0][1]);  // a row: (1, 2)
    outputBuffer[3] = uint(c[0][1]);  // a column: (1, 2), so [0][1] is the next column's first word, 3
    outputBuffer[4] = uint(r[1][0] * 10 + c[1][0]);
    outputBuffer[5] = scale;
}
