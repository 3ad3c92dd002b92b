// `noise` (HLSL's legacy tx_1_0 function) has no translation on SPIR-V or GLSL: a located E0002.
RWStructuredBuffer<float> outputBuffer;
[numthreads(1, 1, 1)]
void computeMain() { outputBuffer[0] = noise(1.5); }
