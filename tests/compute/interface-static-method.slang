// Static methods as interface requirements, called on a generic parameter type: T.identity(), T.combine().
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IMonoid {
    static int identity();
    static int combine(int a, int b);
};
struct Sum : IMonoid {
    static int identity() { return 0; }
    static int combine(int a, int b) { return a + b; }
};
struct Product : IMonoid {
    static int identity() { return 1; }
    static int combine(int a, int b) { return a * b; }
};

int fold<M : IMonoid>(int n) {
    int acc = M.identity();
    for (int i = 1; i <= n; ++i) acc = M.combine(acc, i);
    return acc;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = fold<Sum>(10);
    outputBuffer[1] = fold<Product>(5);
    outputBuffer[2] = Sum::combine(Product.identity(), 41);
}
