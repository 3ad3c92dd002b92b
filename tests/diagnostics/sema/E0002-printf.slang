// `printf` (shader debug output) is not supported on these targets: a located E0002, never dropped silently.
RWStructuredBuffer<float> outputBuffer;
[numthreads(1, 1, 1)]
void computeMain() { printf("%d\n", 3); outputBuffer[0] = 1.0; }
