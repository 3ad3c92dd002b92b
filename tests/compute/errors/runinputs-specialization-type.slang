// EXPECT_ERROR: runinputs-specialization-type.slang:3:15:
// A specialization argument names a type of the program; an unknown one is the compiler's error, at the line.
//TEST_INPUT: entryPointSpecializationArg NoSuchType
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IValue { int get(); }

[numthreads(2, 1, 1)]
void computeMain<T : IValue>(uint3 id : SV_DispatchThreadID) { T t; outputBuffer[id.x] = t.get(); }
