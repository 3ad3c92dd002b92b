//FACETC-ARGS: -entry computeMain -stage compute
// [unroll] becomes the loop's Unroll control on Vulkan ([[unroll]], GL_EXT_control_flow_attributes), so the
// driver unrolls it; GL's text keeps a plain loop. [loop] and unmarked loops stay plain on both.
RWStructuredBuffer<float> gOut;
static const float kWeights[4] = { 1.0, 2.0, 3.0, 4.0 };
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = 0;
    [unroll]
    for (int i = 0; i < 4; i++)
        sum += kWeights[i] * float(id.x);
    [loop]
    for (int j = 0; j < int(id.x); j++)
        sum += 1.0;
    gOut[id.x] = sum;
}
