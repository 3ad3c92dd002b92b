// arr.getCount(): constant arrays, local arrays, an array parameter of generic size, nested arrays, and an
// array field of a generic struct.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

static const int kTable[] = { 1, 2, 3, 4 };

int sumAll<let N : int>(int a[N]) {
    int s = 0;
    for (int i = 0; i < a.getCount(); i++) s += a[i];
    return s * 10 + a.getCount();
}

struct Ring<let N : int> {
    int items[N];
    int capacity() { return items.getCount(); }
};

[numthreads(1, 1, 1)]
void computeMain() {
    outputBuffer[0] = kTable.getCount() + kTable[2];
    int a[3] = { 1, 2, 3 };
    outputBuffer[1] = a.getCount();
    outputBuffer[2] = sumAll(a);
    float2 m[2][5];
    outputBuffer[3] = m.getCount() * 10 + m[0].getCount();
    Ring<6> ring;
    outputBuffer[4] = ring.capacity();
}
