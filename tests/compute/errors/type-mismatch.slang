// EXPECT_ERROR: type mismatch: 'new Other' for 'gParams' (Params)
// The type after `new` must be the parameter's type.
//TEST_INPUT: set gParams = new Other{ 1 }
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct Params { int a; };
struct Other { int a; };
ParameterBlock<Params> gParams;
RWStructuredBuffer<int> outputBuffer;
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = gParams.a; }
