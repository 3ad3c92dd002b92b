// int16_t / uint16_t and int8_t / uint8_t arithmetic wraps at its own width on Vulkan
// (GL_EXT_shader_explicit_arithmetic_types_int16 / _int8); llvmpipe's GL has neither: a located error.
//FACET-UNSUPPORTED-ON: gl-egl,gl-osmesa: has no 16-bit integers
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int16_t big = int16_t(32767);
    outputBuffer[0] = int(big + int16_t(1));                 // wraps to -32768
    uint16_t top = uint16_t(65535);
    outputBuffer[1] = int(top + uint16_t(1));                // 0
    uint16_t m = uint16_t(300);
    outputBuffer[2] = int(m * m);                            // 90000 mod 65536
    outputBuffer[3] = int(uint16_t(70000));                  // the low 16 bits
    outputBuffer[4] = int(int16_t(-5)) * 3;
    int8_t s = int8_t(127);
    outputBuffer[5] = int(s + int8_t(1));                    // -128
    uint8_t u = uint8_t(200);
    outputBuffer[6] = int(u + uint8_t(100));                 // 44
    outputBuffer[7] = int(int8_t(-7) / int8_t(2));           // truncates: -3
    outputBuffer[8] = int(uint8_t(255) >> 4);
    int16_t2 pair = int16_t2(int16_t(-300), int16_t(400)) * int16_t(100);  // -30000, 40000 wraps
    outputBuffer[9] = int(pair.x) + int(pair.y);
}
