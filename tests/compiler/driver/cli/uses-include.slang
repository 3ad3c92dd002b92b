#include "scale.slangh"
RWStructuredBuffer<float> outputBuffer;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = SCALE_FROM_INCLUDE; }
