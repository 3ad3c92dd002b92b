// ConstantBuffer<T> whose T holds resources (Slang): T's data in the constant buffer, its buffers bound beside
// it under their paths (params.values, params.extra.weights), read through the constant buffer.
//TEST_INPUT:cbuffer(data=[3 0 0 0 7 0 0 0]):name=params
//TEST_INPUT:ubuffer(data=[10 20 30 40], stride=4):name=params.values
//TEST_INPUT:ubuffer(data=[1 2 3 4], stride=4):name=params.extra.weights
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct Extra {
    int offset;
    StructuredBuffer<int> weights;
};

struct Params {
    int scale;
    StructuredBuffer<int> values;
    Extra extra;
};

ConstantBuffer<Params> params;
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    outputBuffer[i] = params.values[i] * params.scale + params.extra.weights[i] * params.extra.offset;
}
