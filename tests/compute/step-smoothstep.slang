// step (edge <= x gives 1) and smoothstep at the ends and the middle of its range.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = step(1.0, 0.5);
    outputBuffer[1] = step(1.0, 1.0);
    outputBuffer[2] = step(1.0, 2.0);
    outputBuffer[3] = smoothstep(0.0, 1.0, -1.0);
    outputBuffer[4] = smoothstep(0.0, 1.0, 0.5);
    outputBuffer[5] = smoothstep(2.0, 4.0, 5.0);
    outputBuffer[6] = smoothstep(0.0, 4.0, 1.0);
}
