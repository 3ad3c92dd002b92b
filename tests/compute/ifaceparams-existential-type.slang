// Slang's older test inputs: globalExistentialType / entryPointExistentialType give the interface-typed
// parameters' types alone, while globalSpecializationArg gives the type_param's; each list is taken in its
// own order, whatever the declarations interleave.
//TEST_INPUT: globalExistentialType Adder
//TEST_INPUT: globalSpecializationArg Halver
//TEST_INPUT: entryPointExistentialType Negator
//TEST_INPUT:uniform(data=[10]):name=gOp.amount
//TEST_INPUT:uniform(data=[-1]):name=local.sign
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IOp { int apply(int x); }
struct Adder : IOp { int amount; int apply(int x) { return x + amount; } }
struct Negator : IOp { int sign; int apply(int x) { return sign * x; } }

interface IStatic { static int run(int x); }
struct Halver : IStatic { static int run(int x) { return x / 2; } }

IOp gOp;
type_param S : IStatic;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID, uniform IOp local) {
    outputBuffer[0] = gOp.apply(4);
    outputBuffer[1] = S.run(gOp.apply(20));
    outputBuffer[2] = local.apply(S.run(gOp.apply(0)));
}
