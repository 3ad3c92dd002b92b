// `operator()` on a struct: a value of the type called like a function, with overloads by argument count.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Polynomial {
    int c0;
    int c1;
    int c2;
    int operator()(int x) { return c0 + c1 * x + c2 * x * x; }
    int operator()() { return c0; }
    int operator()(int x, int y) { Polynomial q = this; return q(x) + q(y); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Polynomial p = { 1, 2, 3 };
    outputBuffer[0] = p(2);
    outputBuffer[1] = p();
    outputBuffer[2] = p(-1) * 10 + p(0);
    outputBuffer[3] = p(1, 3);
}
