// ubuffer data is raw words whatever its stride says, as in Slang's harness: stride=4 data fills a structured
// buffer of 16-byte elements, and an `out` buffer of float4 given 6 words is padded to whole elements on the
// device while only the 6 words given are printed.
struct Item
{
    float2 pos;
    int id;
    int pad;
};

//TEST_INPUT:ubuffer(data=[1.0 2.0 7 0  3.0 4.5 8 0], stride=4):name=items
StructuredBuffer<Item> items;

//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=vectors
RWStructuredBuffer<float4> vectors;

[numthreads(2, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    Item item = items[id.x];
    outputBuffer[id.x * 3 + 0] = int(item.pos.x * 10.0);
    outputBuffer[id.x * 3 + 1] = int(item.pos.y * 10.0);
    outputBuffer[id.x * 3 + 2] = item.id;
    vectors[id.x] = float4(item.pos, float(item.id), 0.5);
}
