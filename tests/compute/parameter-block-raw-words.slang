// `cbuffer(data=[...])` fills a ParameterBlock's uniform data with raw words (std140: b at 16).
//TEST_INPUT:cbuffer(data=[6 0 0 0  1.0 2.0 3.0 0]):name=gParams
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
struct Params {
    int a;
    float3 b;
};
ParameterBlock<Params> gParams;
RWStructuredBuffer<float> outputBuffer;

[numthreads(3, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[dispatchThreadID.x] = gParams.b[dispatchThreadID.x] * float(gParams.a);
}
