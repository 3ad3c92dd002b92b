// An entry point's ParameterBlock<I> parameter (uniform without the word) and its generic parameter: the
// entry point's specialization arguments are its declared generic parameters first, then its
// interface-typed parameters (Slang's order), after the global ones (a type_param here).
//TEST_INPUT: globalSpecializationArg Twice
//TEST_INPUT: entryPointSpecializationArg Plus
//TEST_INPUT: entryPointSpecializationArg Pair
//TEST_INPUT: set source = new Pair{ 40, 2 }
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IStep { static int step(int x); }
struct Twice : IStep { static int step(int x) { return 2 * x; } }
struct Plus : IStep { static int step(int x) { return x + 5; } }

interface ISource { int first(); int second(); }
struct Pair : ISource {
    int a;
    int b;
    int first() { return a; }
    int second() { return b; }
}

type_param G : IStep;

[numthreads(1, 1, 1)]
void computeMain<E : IStep>(uint3 dispatchThreadID : SV_DispatchThreadID, ParameterBlock<ISource> source) {
    outputBuffer[0] = G.step(source.first());
    outputBuffer[1] = E.step(source.second());
    outputBuffer[2] = E.step(G.step(source.first() + source.second()));
}
