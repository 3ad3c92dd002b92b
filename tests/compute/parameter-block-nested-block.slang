// A ParameterBlock<U> field inside a ParameterBlock: a block of its own (its own set), filled as a nested object.
//TEST_INPUT: set gOuter = new Outer{ 3, new Inner{ 40, out ubuffer(data=[0 0 0 0], stride=4) } }
struct Inner {
    int base;
    RWStructuredBuffer<int> output;
};
struct Outer {
    int step;
    ParameterBlock<Inner> inner;
};
ParameterBlock<Outer> gOuter;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    gOuter.inner.output[dispatchThreadID.x] = gOuter.inner.base + int(dispatchThreadID.x) * gOuter.step;
}
