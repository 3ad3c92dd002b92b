// `import` of a module found on the search path (tests/compute/modules): its struct, interface and functions.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
import arith;

RWStructuredBuffer<int> outputBuffer;

struct Times : IUnary {
    int k;
    int apply(int x) { return x * k; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    AddN add = { 5 };
    Times times = { 3 };
    outputBuffer[0] = applyTwice(add, 1);
    outputBuffer[1] = applyTwice(times, 2);
    outputBuffer[2] = cube(4);
}
