// HLSL's % on signed integers takes the sign of the dividend (C semantics), whatever the target's own rule.
//TEST_INPUT:ubuffer(data=[-7 7 -7 3 -3 -3], stride=4):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
StructuredBuffer<int> inputBuffer;
RWStructuredBuffer<int> outputBuffer;

[numthreads(3, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    outputBuffer[i] = inputBuffer[2 * i] % inputBuffer[2 * i + 1];
}
