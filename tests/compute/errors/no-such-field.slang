// EXPECT_ERROR: has no field 'scal'
// A field path must name fields the type has.
//TEST_INPUT:uniform(data=[1.0]):name=gParams.scal
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct Params { float scale; };
ConstantBuffer<Params> gParams;
RWStructuredBuffer<float> outputBuffer;
[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[id.x] = gParams.scale; }
