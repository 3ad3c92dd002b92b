// A cbuffer member written by its own name (cbuffer members are globals in the language).
//TEST_INPUT:uniform(data=[9]):name=gB
//TEST_INPUT:uniform(data=[2]):name=gA
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
cbuffer Settings {
    int gA;
    int gB;
};
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = gA * 10 + gB;
    outputBuffer[1] = gB - gA;
}
