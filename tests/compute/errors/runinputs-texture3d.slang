// EXPECT_ERROR: runinputs-texture3d.slang:4:15: error: Texture3D: the RHI makes 2D and cube textures only
// Texture1D and Texture3D inputs are read, but the RHI has neither: an error naming the input, located at it.
// (The error comes when the texture is made, after compiling.)
//TEST_INPUT: Texture3D(size=4, content=one):name=gVolume
Texture3D gVolume;
//TEST_INPUT:ubuffer(data=[0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { outputBuffer[0] = gVolume.Load(int4(0, 0, 0, 0)).x; }
