// A ParameterBlock<T> and a ConstantBuffer<T> used as values of their T, as Slang allows: initializers (of a
// struct holding a buffer too), an argument to a function taking T, and an argument from which a generic
// S : IScale is inferred as the element.
//TEST_INPUT: set gBlock = new Scaled{ 3, ubuffer(data=[1 2 3 4], stride=4) }
//TEST_INPUT:cbuffer(data=[10 0 0 0]):name=gOffset
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
interface IScale {
    int apply(int i);
};
struct Scaled : IScale {
    int factor;
    StructuredBuffer<int> values;
    int apply(int i) { return values[i] * factor; }
};
struct Offset {
    int amount;
};
ParameterBlock<Scaled> gBlock;
ConstantBuffer<Offset> gOffset;
RWStructuredBuffer<int> outputBuffer;

int viaConcrete(Scaled s, int i) { return s.apply(i); }
int viaGeneric<S : IScale>(S s, int i) { return s.apply(i) * 100; }
int amountOf(Offset o) { return o.amount; }

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = int(dispatchThreadID.x);
    Offset offset = gOffset;
    Scaled local = gBlock;
    outputBuffer[i] = viaConcrete(gBlock, i) + viaGeneric(gBlock, i) + amountOf(gOffset) * 1000 + offset.amount +
                      local.factor * 100000;
}
