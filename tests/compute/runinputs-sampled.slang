// Sampling through a `Sampler` input: Slang's harness sampler filters linearly and wraps, so halfway between
// two texel centres gives their mean, and at u = 0 texel 0 mixes with the last one. A TextureCube input holds
// the content on each of its six faces; directions through a face's texel centre read that texel.
//TEST_INPUT: Texture2D(size=4, content=gradient, format=R32_FLOAT, mipMaps=1):name=tGrad
Texture2D<float> tGrad;
//TEST_INPUT: TextureCube(size=4, content=chessboard, mipMaps=1):name=tCube
TextureCube tCube;
//TEST_INPUT: Sampler:name=samp
SamplerState samp;

//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

uint scaled(float v) { return uint(round(v * 510.0)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    outputBuffer[0] = scaled(tGrad.SampleLevel(samp, float2(0.375, 0.125), 0));  // texel 1
    outputBuffer[1] = scaled(tGrad.SampleLevel(samp, float2(0.25, 0.125), 0));   // halfway 0-1
    outputBuffer[2] = scaled(tGrad.SampleLevel(samp, float2(0.5, 0.625), 0));    // halfway 1-2
    outputBuffer[3] = scaled(tGrad.SampleLevel(samp, float2(0.0, 0.125), 0));    // wraps: halfway 3-0
    // +X face: u = (1 - z) / 2, v = (1 - y) / 2 for x = 1.
    outputBuffer[4] = scaled(tCube.SampleLevel(samp, float3(1.0, 0.25, 0.25), 0).r);    // texel (1, 1)
    outputBuffer[5] = scaled(tCube.SampleLevel(samp, float3(1.0, 0.25, -0.25), 0).r);   // texel (2, 1)
    // -Y face: u = (1 + x) / 2, v = (1 - z) / 2 for y = -1.
    outputBuffer[6] = scaled(tCube.SampleLevel(samp, float3(0.25, -1.0, -0.25), 0).r);  // texel (2, 2)
    outputBuffer[7] = scaled(tCube.SampleLevel(samp, float3(-0.75, -1.0, 0.25), 0).g);  // texel (0, 1)
    outputBuffer[8] = scaled(tCube.SampleLevel(samp, float3(0.0, 0.0, 1.0), 0).r);      // +Z centre: mean of 4
    outputBuffer[9] = scaled(tCube.SampleLevel(samp, float3(1.0, 0.25, 0.25), 0).a);
}
