//FACETC-ARGS: -entry computeMain -stage compute
// unorm / snorm texel elements: 8-bit normalized image formats (rgba8, rg8_snorm, r8_snorm) for storage images
// and read-write typed buffers; a read-only typed buffer has no format in GLSL (the bound view gives it).
RWTexture2D<unorm float4> color;
RWTexture2D<snorm float2> normals;
RWBuffer<snorm float> weights;
Buffer<unorm float4> palette;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    color[uint2(0, 0)] = palette[2];
    normals[uint2(1, 1)] = float2(-0.5, 0.5);
    weights[3] = -1.0;
    outputBuffer[0] = color[uint2(0, 0)].x + normals[uint2(1, 1)].y + weights[3];
}
