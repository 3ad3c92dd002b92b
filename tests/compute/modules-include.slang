// A module of several files (`module`, `implementing`, `__include` in its identifier, string, subfolder and
// self forms), imported by a name whose underscores are its file name's hyphens; public declarations only.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
import shader_toy;

RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Ripple r = makeRipple(3);
    outputBuffer[0] = r.height(2);
    outputBuffer[1] = paletteIndex(7);
    outputBuffer[2] = toyScale(5);
    outputBuffer[3] = r.peak();
}
