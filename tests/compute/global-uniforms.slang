// Loose global uniforms live in the implicit $Globals block; each is written by name.
//TEST_INPUT:uniform(data=[3]):name=gScale
//TEST_INPUT:uniform(data=[0.5 -1.5]):name=gBias
//TEST_INPUT: set gCount = 4
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
uniform int gScale;
uniform float2 gBias;
uniform uint gCount;
RWStructuredBuffer<float> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    outputBuffer[i] = float(i * gScale) + (i % 2 == 0 ? gBias.x : gBias.y) + float(gCount);
}
