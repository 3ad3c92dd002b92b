// Combined texture-samplers (Slang's Sampler2D<T>: a texture and its sampler in one binding, GLSL sampler2D):
// SampleLevel, SampleGrad, Load, operator[], GetDimensions (with and without the mip level) for float4,
// float3 and float elements, textures of ones and of zeros.
//TEST_INPUT: TextureSampler2D(size=4, content=one):name=ones
//TEST_INPUT: TextureSampler2D(size=8, content=zero):name=zeros
//TEST_INPUT: TextureSampler2D(size=2, content=one, mipMaps=1):name=single
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
Sampler2D ones;
Sampler2D<float3> zeros;
Sampler2D<float> single;
RWStructuredBuffer<uint> outputBuffer;

uint thousandths(float v) { return uint(round(v * 1000.0)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float4 a = ones.SampleLevel(float2(0.375, 0.625), 0.0);
    outputBuffer[0] = thousandths(a.x + a.y + a.z + a.w);
    float3 z = zeros.SampleLevel(float2(0.5, 0.5), 0.0) + float3(1.0, 2.0, 3.0);
    outputBuffer[1] = thousandths(z.x * 100.0 + z.y * 10.0 + z.z);
    outputBuffer[2] = thousandths(single.SampleLevel(float2(0.25, 0.75), 0.0) * 7.0);
    outputBuffer[3] = thousandths(ones.SampleGrad(float2(0.5, 0.5), float2(0.0, 0.0), float2(0.0, 0.0)).y * 3.0);
    outputBuffer[4] = thousandths(ones.Load(int3(3, 2, 0)).w * 5.0);
    outputBuffer[5] = thousandths(single[uint2(1, 1)] * 9.0);
    outputBuffer[6] = thousandths(zeros[uint2(7, 7)].x + 0.5);
    uint w, h;
    ones.GetDimensions(w, h);
    outputBuffer[7] = w * 100 + h;
    zeros.GetDimensions(w, h);
    outputBuffer[8] = w * 100 + h;
    uint levels;
    single.GetDimensions(0, w, h, levels);
    outputBuffer[9] = w * 100 + h * 10 + levels;
    float fw, fh;
    zeros.GetDimensions(fw, fh);
    outputBuffer[10] = uint(fw + fh);
    outputBuffer[11] = thousandths(ones.SampleLevel(float2(0.5, 0.5), 0.0, int2(1, -1)).z * 2.0);
}
