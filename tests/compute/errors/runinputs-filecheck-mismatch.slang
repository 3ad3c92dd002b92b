// EXPECT_ERROR: CHECK check failed: the next line does not match '99'
// filecheck-buffer=CHECK compares the output with the CHECK lines; a mismatch fails the run, naming the line.
//TEST(compute):COMPARE_COMPUTE_EX(filecheck-buffer=CHECK):-slang -compute -output-using-type
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(2, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = int(id.x) + 10; }

// CHECK: 10
// CHECK-NEXT: 99
