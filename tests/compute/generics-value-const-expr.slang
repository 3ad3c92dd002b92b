// Generic value parameters in constant expressions: array sizes `N * 2` and `N + 1`, casts of N to float
// and uint, N in a nested generic argument, and a static const array whose size is a static const expression.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

static const int kBase = 3;
static const int kTable[kBase * 2] = { 1, 2, 3, 4, 5, 6 };

struct Buf<let N : int> {
    int data[N * 2];
    int size() { return N * 2; }
};

int fill<let N : int>() {
    int tmp[N + 1];
    for (int i = 0; i < N + 1; ++i) tmp[i] = i;
    int s = 0;
    for (int i = 0; i < N + 1; ++i) s += tmp[i];
    return s;
}

float half<let N : int>() { return float(N) / 2.0; }
uint asUnsigned<let N : int>() { return uint(N) * 3u; }

int nested<let N : int>() {
    Buf<N + 1> b;
    return b.size();
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Buf<3> b;
    outputBuffer[0] = b.size();
    outputBuffer[1] = fill<4>();
    outputBuffer[2] = int(half<5>() * 10.0) * 100 + int(asUnsigned<7>());
    outputBuffer[3] = nested<2>();
    int s = 0;
    for (int i = 0; i < kBase * 2; ++i) s += kTable[i];
    outputBuffer[4] = s;
}
