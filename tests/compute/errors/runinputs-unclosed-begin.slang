// EXPECT_ERROR: runinputs-unclosed-begin.slang:3:15: error: this begin_object or begin_array has no 'end'
// A begin_object or begin_array must be closed by an `end` line.
//TEST_INPUT: begin_object(type=Params):name=gParams
//TEST_INPUT: uniform(data=[5]):name=count
struct Params { int count; };
ParameterBlock<Params> gParams;
//TEST_INPUT:ubuffer(data=[0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[0] = gParams.count; }
