// EXPECT_ERROR: size mismatch: 1 values for 'gParams' (Params), which has 2 fields
// `new Type{...}` gives every field, in order.
//TEST_INPUT: set gParams = new Params{ 1 }
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct Params { int a; int b; };
ParameterBlock<Params> gParams;
RWStructuredBuffer<int> outputBuffer;
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = gParams.a + gParams.b; }
