// An array of float4 in a cbuffer, indexed by the thread id.
//TEST_INPUT:cbuffer(data=[1.0 2.0 3.0 4.0  5.0 6.0 7.0 8.0  9.0 10.0 11.0 12.0  2 0 0 0]):name=Palette
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
cbuffer Palette {
    float4 gColors[3];
    int gChannel;
};
RWStructuredBuffer<float> outputBuffer;

[numthreads(3, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float4 c = gColors[dispatchThreadID.x];
    outputBuffer[dispatchThreadID.x] = c[gChannel] + c.w;
}
