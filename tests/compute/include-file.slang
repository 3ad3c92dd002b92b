// #include of a file found next to the including file, bringing a function and a macro.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
#include "modules/helpers.slangh"

RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[dispatchThreadID.x] = helperTriple(int(dispatchThreadID.x)) + HELPER_BIAS;
}
