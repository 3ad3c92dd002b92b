// Texture formats by Slang's names, content converted as its harness converts it (each 8-bit channel times
// 1/255 in float, to half for 16-bit floats), and its mip chains: every level by default (log2(size) + 1),
// mipMaps=N levels when given, each level's content made at that level's size.
//TEST_INPUT: Texture2D(size=4, content=gradient, format=R32_FLOAT):name=tFloat
Texture2D<float> tFloat;
//TEST_INPUT: Texture2D(size=8, content=gradient, format=R32G32B32A32_FLOAT):name=tMips
Texture2D<float4> tMips;
//TEST_INPUT: Texture2D(size=8, content=chessboard, format=R16G16B16A16_FLOAT, mipMaps=2):name=tHalf
Texture2D<float4> tHalf;

//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    for (int x = 0; x < 4; ++x)
        outputBuffer[x] = asuint(tFloat.Load(int3(x, 2, 0)));
    uint w, h, levels;
    tMips.GetDimensions(0, w, h, levels);
    outputBuffer[4] = levels;
    tHalf.GetDimensions(0, w, h, levels);
    outputBuffer[5] = levels;
    float4 level1 = tMips.Load(int3(3, 1, 1));  // level 1 is 4 texels wide
    outputBuffer[6] = asuint(level1.r);
    outputBuffer[7] = asuint(level1.g);
    outputBuffer[8] = asuint(level1.a);
    float4 level2 = tMips.Load(int3(1, 0, 2));  // level 2 is 2 texels wide
    outputBuffer[9] = asuint(level2.r);
    outputBuffer[10] = asuint(level2.g);
    outputBuffer[11] = asuint(tHalf.Load(int3(5, 1, 0)).r);   // x >= 4, y < 4: gray
    outputBuffer[12] = asuint(tHalf.Load(int3(1, 1, 0)).r);   // white
    outputBuffer[13] = asuint(tHalf.Load(int3(3, 0, 1)).g);   // level 1, 4 wide: x >= 2, y < 2: gray
    outputBuffer[14] = asuint(tHalf.Load(int3(5, 1, 0)).a);
    outputBuffer[15] = w;
}
