// Slang's object form as its own tests write it: `new{ ... }` without a type, fields given by name in any
// order, an array given fewer elements than it has (the rest stay zero), a nested `new T{...}` with named
// fields, and a trailing ';' after the value.
struct Inner
{
    int a;
    float b;
};

struct Params
{
    int count;
    int values[4];
    Inner inner;
    float scale;
};

//TEST_INPUT: set gParams = new{ scale: 2.5, values: [ 10, 20 ], inner: new Inner{ b: 0.5, a: 3 }, count: 7 };
ConstantBuffer<Params> gParams;

//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    outputBuffer[0] = gParams.count;
    for (int i = 0; i < 4; ++i)
        outputBuffer[1 + i] = gParams.values[i];
    outputBuffer[5] = gParams.inner.a;
    outputBuffer[6] = int(gParams.inner.b * 4.0);
    outputBuffer[7] = int(gParams.scale * 2.0);
}
