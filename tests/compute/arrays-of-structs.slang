// An array of structs: fields of elements written in a loop, an element copied out, a field updated in place.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Item {
    int id;
    int count;
};

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Item items[4];
    for (int i = 0; i < 4; ++i) {
        items[i].id = i + 1;
        items[i].count = (i + 1) * 10;
    }
    int t = int(dispatchThreadID.x);
    items[t].count += 5;
    Item copy = items[3 - t];
    outputBuffer[t] = items[t].count * 100 + copy.id;
}
