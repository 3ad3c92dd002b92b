// half / float16_t arithmetic in 16 bits on Vulkan (GL_EXT_shader_explicit_arithmetic_types_float16, the
// device's shaderFloat16); llvmpipe's GL has no 16-bit floats: a located error naming the type and the target.
//FACET-UNSUPPORTED-ON: gl-egl,gl-osmesa: has no 16-bit floats
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    half a = half(1.5);
    half b = half(2.25);
    outputBuffer[0] = int(float(a * b) * 1000.0);          // 3.375, exact in half
    half tenth = half(0.1);                                 // rounded to half's 11-bit significand
    outputBuffer[1] = int(float(tenth) * 100000.0);
    float16_t3 v = float16_t3(1, 2, 3) + half3(0.5, 0.5, 0.5);
    outputBuffer[2] = int(float(v.x + v.y + v.z) * 10.0);
    half big = half(60000.0) + half(10000.0);               // beyond 65504: infinity in half
    outputBuffer[3] = isinf(big) ? 1 : 0;
    half2 w = half2(3.0, -0.75);
    outputBuffer[4] = int(float(dot(w, w)) * 10000.0);
    outputBuffer[5] = int(float(max(w.x, w.y)));
    half third = half(1.0) / half(3.0);
    outputBuffer[6] = int(float(third) * 1000000.0);
    outputBuffer[7] = asint(float(half(-2.5)));
}
