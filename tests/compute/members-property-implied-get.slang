// Interface property requirements written `property T name;` and `{ get; }` (read-only), met by fields and
// by computed properties, read through generic code.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IItem {
    property int id;
    property weight : int { get; }
}

struct Apple : IItem {
    int id;
    int weight;
};

struct Crate : IItem {
    int count;
    property int id { get { return 900 + count; } }
    property int weight { get { return count * 150; } }
};

int describe<T : IItem>(T item) { return item.id * 1000 + item.weight; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Apple a = { 7, 180 };
    Crate c;
    c.count = 3;
    outputBuffer[0] = describe(a);
    outputBuffer[1] = describe(c);
    outputBuffer[2] = a.id + c.id;
    outputBuffer[3] = c.weight;
}
