// `uniform(data=[...])` writes words at the offset of one field path: a ConstantBuffer's nested array element.
//TEST_INPUT:uniform(data=[2.5]):name=gParams.scale
//TEST_INPUT:uniform(data=[7]):name=gParams.items[1].count
//TEST_INPUT:uniform(data=[3 4]):name=gParams.items[0]
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
struct Item {
    int id;
    int count;
};
struct Params {
    float scale;
    Item items[2];
};
ConstantBuffer<Params> gParams;
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = int(gParams.scale * 2);
    outputBuffer[1] = gParams.items[0].id;
    outputBuffer[2] = gParams.items[0].count;
    outputBuffer[3] = gParams.items[1].id;
    outputBuffer[4] = gParams.items[1].count;
}
