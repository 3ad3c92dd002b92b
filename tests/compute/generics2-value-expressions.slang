// Generic value parameters in any compile-time integer expression: products and quotients of several
// parameters, shifts, `?:`, casts, in array sizes, vector sizes and generic arguments, and inference of a
// value parameter from an array whose size is such an expression.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int countOf<let K : int>(int a[K]) { return K; }
int widthOf<let K : int>(vector<float, K> v) { return K; }

struct Grid<let N : int, let M : int> {
    int cells[N * M];
    int halves[N / 2 + 1];
    [mutating] int fill() {
        for (int i = 0; i < N * M; ++i) cells[i] = i;
        return countOf(cells) * 100 + countOf(halves);
    }
};

int shifted<let N : int>() { int a[(N << 1)]; return countOf(a); }
int chosen<let N : int>() { int a[N > 2 ? N : 2]; return countOf(a); }
int casted<let N : int>() { int a[int(N) * 2 + (int)1]; return countOf(a); }
int product<let N : int, let M : int>() {
    vector<float, N * M - 2> v = 1.0;
    return widthOf(v);
}
int nested<let N : int>() {
    Grid<N, N + 1> g;
    return g.fill();
}
int modded<let N : int, let M : int>() { int a[N % M + M]; return countOf(a); }
int counted<let N : int, let M : int>() {
    int a[N * M + (N > M ? 1 : 0)];
    int b[N * 2 + 1];
    return a.getCount() * 100 + b.getCount();
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Grid<2, 3> g;
    outputBuffer[0] = g.fill();
    outputBuffer[1] = shifted<3>();
    outputBuffer[2] = chosen<1>() * 10 + chosen<5>();
    outputBuffer[3] = casted<4>();
    outputBuffer[4] = product<2, 2>();
    outputBuffer[5] = nested<3>();
    outputBuffer[6] = modded<7, 3>();
    outputBuffer[7] = g.cells[5];
    outputBuffer[8] = counted<3, 2>();
}
