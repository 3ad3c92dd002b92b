// A generic struct with a type parameter and a value parameter with a default: Ring<T> is Ring<T, 4>.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Ring<T, let Capacity : int = 4> {
    T items[Capacity];
    int head;
    [mutating] void push(T v) {
        items[head] = v;
        head = (head + 1) % Capacity;
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Ring<int> r;
    r.head = 0;
    for (int i = 0; i < 4; ++i) r.items[i] = 0;
    for (int j = 1; j <= 6; ++j) r.push(j);
    Ring<int, 2> small;
    small.head = 0;
    small.push(7);
    small.push(8);
    small.push(9);
    outputBuffer[0] = r.items[0] * 1000 + r.items[1] * 100 + r.items[2] * 10 + r.items[3];
    outputBuffer[1] = r.head;
    outputBuffer[2] = small.items[0] * 10 + small.items[1];
}
