// A ConstantBuffer<T> filled with the object form, field by field: `set gParams = new Params{ ... }`.
//   std140: scale@0, offsets@16 (an int3 starts a new row), count@28 (fits after it)
//TEST_INPUT: set gParams = new Params{ 2.5, { 1, -2, 3 }, 4 }
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct Params {
    float scale;
    int3 offsets;
    int count;
};
ConstantBuffer<Params> gParams;
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = int(gParams.scale * float(gParams.count));
    outputBuffer[1] = gParams.offsets.x;
    outputBuffer[2] = gParams.offsets.y * 10 + gParams.offsets.z;
    outputBuffer[3] = gParams.count;
}
