// ConstantBuffer<T> of a struct, filled with raw words; members read through the parameter's name.
//TEST_INPUT:cbuffer(data=[0.5 1.0 2.0 4.0  3 0 0 0]):name=gParams
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct Params {
    float4 scale;
    int count;
};
ConstantBuffer<Params> gParams;
RWStructuredBuffer<float> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    outputBuffer[i] = gParams.scale[i] * float(gParams.count);
}
