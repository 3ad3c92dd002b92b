// RWTexture2D inputs: a format by Slang's name with gradient content (channel / 255 in float), one whose
// format comes from the element type, and a chessboard in RGBA32F; the shader reads them and writes one.
//TEST_INPUT: RWTexture2D(size=4, content=gradient, format=R32_FLOAT):name=gGrad
RWTexture2D<float> gGrad;
//TEST_INPUT: RWTexture2D(size=4, content=chessboard, format=R32G32B32A32_FLOAT):name=gChess
RWTexture2D<float4> gChess;
//TEST_INPUT: set gCount = RWTexture2D(size=2, content=zero)
RWTexture2D<uint> gCount;

//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    int x = int(id.x);
    outputBuffer[x] = asuint(gGrad[int2(x, 0)]);
    outputBuffer[4 + x] = asuint(gGrad[int2(3, x)]);
    float4 chess = gChess[int2(x, 1)];
    outputBuffer[8 + x] = asuint(chess.r);
    gCount[int2(x % 2, x / 2)] = uint(x * 10 + 1);
    AllMemoryBarrierWithGroupSync();
    outputBuffer[12 + x] = gCount[int2((x + 1) % 2, ((x + 1) % 4) / 2)];
}
