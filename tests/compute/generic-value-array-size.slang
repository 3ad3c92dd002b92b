// A generic value parameter `let N : int` as the size of an array field and the bound of loops over it.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Stack<let N : int> {
    int items[N];
    int size;
    [mutating] void push(int v) {
        if (size < N) { items[size] = v; size++; }
    }
    int sum() {
        int s = 0;
        for (int i = 0; i < N; ++i) s += (i < size) ? items[i] : 0;
        return s;
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Stack<3> small;
    small.size = 0;
    for (int i = 1; i <= 5; ++i) small.push(i * 10);
    Stack<8> big;
    big.size = 0;
    for (int j = 1; j <= 5; ++j) big.push(j * 10);
    outputBuffer[0] = small.sum();
    outputBuffer[1] = big.sum();
    outputBuffer[2] = small.size * 10 + big.size;
}
