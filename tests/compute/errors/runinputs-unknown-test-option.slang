// EXPECT_ERROR: runinputs-unknown-test-option.slang:3:1: error: //TEST:COMPARE_COMPUTE: unknown option '-frobnicate'
// An option of a //TEST line facet-run does not know is an error naming it and its line.
//TEST:COMPARE_COMPUTE:-vk -compute -frobnicate
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(2, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = int(id.x); }
