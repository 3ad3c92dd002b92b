// ParameterBlock<I> and ConstantBuffer<I> of an interface I are specialization parameters; specialized, the
// block holds the concrete type's data and resources in place (Slang's layout), and the entry point's
// interface-typed `uniform` parameter takes the entry point's argument after the global ones.
//TEST_INPUT: globalSpecializationArg Table
//TEST_INPUT: globalSpecializationArg Offset
//TEST_INPUT: entryPointSpecializationArg Scaled
//TEST_INPUT: set gSource = new Table{ ubuffer(data=[5 6 7 8], stride=4), 10 }
//TEST_INPUT:cbuffer(data=[1000]):name=gShift
//TEST_INPUT:uniform(data=[3]):name=filter.factor
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface ISource {
    int fetch(int i);
}
struct Table : ISource {
    StructuredBuffer<int> values;
    int scale;
    int fetch(int i) { return values[i] * scale; }
}
struct Constant : ISource {
    int value;
    int fetch(int i) { return value; }
}

interface IShift {
    int shift(int x);
}
struct Offset : IShift {
    int amount;
    int shift(int x) { return x + amount; }
}

interface IFilter {
    int filter(int x);
}
struct Scaled : IFilter {
    int factor;
    int filter(int x) { return x * factor; }
}

ParameterBlock<ISource> gSource;
ConstantBuffer<IShift> gShift;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID, uniform IFilter filter) {
    for (int i = 0; i < 4; ++i)
        outputBuffer[i] = filter.filter(gShift.shift(gSource.fetch(i)));
}
