// A ParameterBlock<T> of plain data, filled field by field with `set NAME = new T{ ... }`.
//TEST_INPUT: set gParams = new Params{ 5, 2.5, -3 }
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct Params {
    int count;
    float scale;
    int offset;
};
ParameterBlock<Params> gParams;
RWStructuredBuffer<float> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float i = float(dispatchThreadID.x);
    outputBuffer[dispatchThreadID.x] = i * gParams.scale + float(gParams.count + gParams.offset);
}
