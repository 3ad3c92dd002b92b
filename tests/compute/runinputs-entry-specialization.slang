// `//TEST_INPUT: entryPointSpecializationArg T` gives a generic entry point its type argument (Slang's order:
// global arguments first, then the entry point's); here the entry point's only parameter.
interface IValue
{
    int get(int index);
}

struct Doubler : IValue
{
    int get(int index) { return index * 2; }
}

struct Squarer : IValue
{
    int get(int index) { return index * index; }
}

//TEST_INPUT: entryPointSpecializationArg Squarer
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain<T : IValue>(uint3 id : SV_DispatchThreadID)
{
    T value;
    outputBuffer[id.x] = value.get(int(id.x) + 1);
}
