// A cbuffer filled with raw words by `cbuffer(data=[...])`; its members are read as globals.
//TEST_INPUT:cbuffer(data=[3 -4 0 0]):name=Params
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
cbuffer Params {
    int gScale;
    int gOffset;
};
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[dispatchThreadID.x] = int(dispatchThreadID.x) * gScale + gOffset;
}
