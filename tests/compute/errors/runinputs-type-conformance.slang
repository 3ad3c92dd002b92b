// EXPECT_ERROR: runinputs-type-conformance.slang:5:15: error: type_conformance Impl:IValue: the compiler's API takes no type conformances yet
// type_conformance is read (with its id) but the compiler's API has no way to take it yet: an error, never a
// run whose dynamic dispatch could use other ids.
interface IValue { int get(); }
//TEST_INPUT: type_conformance Impl:IValue = 3
struct Impl : IValue { int get() { return 1; } }
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(2, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = int(id.x); }
