// Raw words into a ParameterBlock's uniform data at the std140 offsets of mixed fields:
//   a@0  b@16 (float3 starts a row)  c@28  d@32
//TEST_INPUT:cbuffer(data=[6 0 0 0  1.0 2.0 3.0 0.5  4.0 8.0 0 0]):name=gParams
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
struct Params {
    int a;
    float3 b;
    float c;
    float2 d;
};
ParameterBlock<Params> gParams;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = float(gParams.a);
    outputBuffer[1] = gParams.b.x;
    outputBuffer[2] = gParams.b.y;
    outputBuffer[3] = gParams.b.z;
    outputBuffer[4] = gParams.c;
    outputBuffer[5] = gParams.d.x;
    outputBuffer[6] = gParams.d.y;
}
