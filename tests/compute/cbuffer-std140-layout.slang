// std140 offsets in a cbuffer: a float3 starts a new 16-byte row, a float after it shares the row, array
// elements take 16 bytes each. The words below are placed at those offsets.
//   a@0  b@16  c@28  d@32  e[0]@48  e[1]@64   (80 bytes)
//TEST_INPUT:cbuffer(data=[1.0 0 0 0  2.0 3.0 4.0 5.0  6.0 7.0 0 0  8.0 0 0 0  9.0 0 0 0]):name=Layout
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
cbuffer Layout {
    float a;
    float3 b;
    float c;
    float2 d;
    float e[2];
};
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = a;
    outputBuffer[1] = b.x;
    outputBuffer[2] = b.y;
    outputBuffer[3] = b.z;
    outputBuffer[4] = c;
    outputBuffer[5] = d.x;
    outputBuffer[6] = d.y;
    outputBuffer[7] = e[0];
    outputBuffer[8] = e[1];
}
