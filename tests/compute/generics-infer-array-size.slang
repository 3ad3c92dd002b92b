// A generic value parameter inferred from an array argument's size, from a local, a struct's field and a
// two-dimensional array.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int sum<let N : int>(int values[N]) {
    int s = 0;
    for (int i = 0; i < N; ++i) s += values[i];
    return s;
}
int count<T, let N : int>(T values[N]) { return N; }
int cells<let R : int, let C : int>(int grid[R][C]) { return R * 10 + C; }

struct Data { int items[5]; };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int a[3] = { 4, 5, 6 };
    Data d;
    for (int i = 0; i < 5; ++i) d.items[i] = i * i;
    float f[7];
    int g[2][4];
    outputBuffer[0] = sum(a);
    outputBuffer[1] = sum(d.items);
    outputBuffer[2] = count(f) * 10 + count(a);
    outputBuffer[3] = cells(g);
}
