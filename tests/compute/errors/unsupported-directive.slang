// EXPECT_ERROR: the TEST_INPUT form 'RWTextureBuffer' of Slang's harness is not supported by facet-run
// Inputs facet-run cannot make are an error that names them.
//TEST_INPUT:RWTextureBuffer(size=4, content=one):name=gTexels
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWBuffer<float> gTexels;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 tid : SV_DispatchThreadID) {
    outputBuffer[0] = gTexels[0];
}
