// Storage images (RWTexture2D, imageLoad / imageStore in GLSL): `[]` writes and reads, Load, GetDimensions,
// compound assignment (+=, |=, ...) of an element, for uint, float and float4 texels.
//TEST_INPUT: RWTexture2D(format=R32Uint, size=4, content=zero):name=counts
//TEST_INPUT: RWTexture2D(format=R_Float32, size=8, content=one):name=weights
//TEST_INPUT: RWTexture2D(format=RGBA32Float, size=2, content=zero):name=colors
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWTexture2D<uint> counts;
RWTexture2D<float> weights;
RWTexture2D<float4> colors;
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    counts[uint2(1, 2)] = 7;
    counts[uint2(1, 2)] += 5;
    counts[uint2(3, 3)] = 0xF0u;
    counts[uint2(3, 3)] |= 0x0Fu;
    outputBuffer[0] = counts[uint2(1, 2)];
    outputBuffer[1] = counts.Load(int2(3, 3));
    outputBuffer[2] = counts[uint2(0, 0)];  // content=zero
    uint w, h;
    counts.GetDimensions(w, h);
    outputBuffer[3] = w * 100 + h;
    weights.GetDimensions(w, h);
    outputBuffer[4] = w * 100 + h;
    outputBuffer[5] = uint(weights[uint2(5, 6)] * 10.0);  // content=one
    weights[uint2(5, 6)] *= 2.5;
    outputBuffer[6] = uint(weights.Load(int2(5, 6)) * 10.0);
    colors[uint2(1, 0)] = float4(1.0, 2.0, 3.0, 4.0);
    colors[uint2(1, 0)] -= float4(0.5, 0.5, 0.5, 0.5);
    float4 c = colors[uint2(1, 0)];
    outputBuffer[7] = uint(c.x * 10.0) * 1000 + uint(c.w * 10.0);
    int2 at = int2(1, 0);
    outputBuffer[8] = uint(colors.Load(at).y * 10.0);
    colors.GetDimensions(w, h);
    outputBuffer[9] = w + h;
}
