// Implicit conversions in mixed expressions: int with float gives float, int with uint gives uint,
// literals adapt, and assignment converts to the variable's type.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

float halve(float x) { return x / 2; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = 3;
    uint u = 4u;
    float x = i + 0.5;
    outputBuffer[0] = asuint(x);
    outputBuffer[1] = i + u;
    outputBuffer[2] = asuint(halve(i));
    float y = 7;
    outputBuffer[3] = asuint(y);
    int truncated = 9.75;
    outputBuffer[4] = truncated;
    float3 v = 2;
    outputBuffer[5] = asuint(v.x + v.y * i);
}
