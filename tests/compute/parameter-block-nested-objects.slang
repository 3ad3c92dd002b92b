// Nested values in the object form: a struct field given as `new Inner{...}`, an array field as `{...}`.
//TEST_INPUT: set gOuter = new Outer{ 1, new Inner{ 2, 3.5 }, { 10, 20, 30 } }
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
struct Inner {
    int id;
    float weight;
};
struct Outer {
    int first;
    Inner inner;
    int values[3];
};
ParameterBlock<Outer> gOuter;
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = gOuter.first;
    outputBuffer[1] = gOuter.inner.id;
    outputBuffer[2] = int(gOuter.inner.weight * 2);
    outputBuffer[3] = gOuter.values[0] + gOuter.values[2];
    outputBuffer[4] = gOuter.values[1];
}
