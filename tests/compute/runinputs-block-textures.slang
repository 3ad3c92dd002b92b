// Textures and samplers inside objects: a ParameterBlock filled by new Material{ value, Texture2D(...), Sampler(...) },
// and elements of a texture array given one by one by path (gTex[1] before gTex[0]).
struct Material { float scale; Texture2D<float> tex; SamplerState samp; };
//TEST_INPUT: set gMat = new Material{ 2.0, Texture2D(size=4, content=gradient, format=R32_FLOAT, mipMaps=1), Sampler(filteringMode=point) }
ParameterBlock<Material> gMat;
//TEST_INPUT: set gTex[1] = Texture2D(size=2, content=one, format=R32_FLOAT)
//TEST_INPUT: set gTex[0] = Texture2D(size=2, content=zero, format=R32_FLOAT)
Texture2D<float> gTex[2];
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    outputBuffer[0] = uint(round(gMat.tex.SampleLevel(gMat.samp, float2(0.9, 0.1), 0) * gMat.scale * 255.0));
    outputBuffer[1] = uint(gTex[0].Load(int3(0, 0, 0)));
    outputBuffer[2] = uint(gTex[1].Load(int3(1, 1, 0)));
}
