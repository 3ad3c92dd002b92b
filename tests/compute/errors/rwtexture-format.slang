// EXPECT_ERROR: unsupported RWTexture2D format 'RGBA8Sint'
// A storage image whose format the RHI does not have is refused with the directive's location.
//TEST_INPUT: RWTexture2D(format=RGBA8Sint, size=4, content=zero):name=gImage
//TEST_INPUT:ubuffer(data=[0], stride=4):out,name=outputBuffer
RWTexture2D<int4> gImage;
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) { outputBuffer[0] = gImage[uint2(0, 0)].x; }
