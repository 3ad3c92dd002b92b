// Generic methods called with some generic arguments explicit and the rest inferred, on a struct with an
// `__init` (a case that once returned 0), through a bound, and on a free function.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IWeight { static int weight(); };
struct Light : IWeight { static int weight() { return 2; } };
struct Heavy : IWeight { static int weight() { return 7; } };

struct Scale {
    int base;
    __init(int b) { base = b; }
    int weigh<W : IWeight, T : IWeight>(T extra) { return base + W.weight() * 10 + T.weight(); }
};

int pick<W : IWeight, let N : int>(int arr[N]) {
    int s = 0;
    for (int i = 0; i < N; ++i) s += arr[i];
    return s * W.weight();
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Scale s = Scale(10);
    Light light;
    Heavy heavy;
    outputBuffer[0] = s.weigh<Heavy>(light);
    outputBuffer[1] = s.weigh<Light>(heavy);
    int a[3] = { 1, 2, 3 };
    outputBuffer[2] = pick<Heavy>(a);
    outputBuffer[3] = Scale(1).weigh<Light, Light>(light);
}
