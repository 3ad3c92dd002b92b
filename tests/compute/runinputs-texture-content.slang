// Texture2D inputs with the contents Slang's harness makes (its default format R8G8B8A8_UNORM, its default
// content `one`): zero, one, a chessboard of halves (white and 0xFF808080), a gradient of x and y.
//TEST_INPUT: Texture2D(size=4, content=zero):name=tZero
Texture2D tZero;
//TEST_INPUT: Texture2D(size=4):name=tOne
Texture2D tOne;
//TEST_INPUT: Texture2D(size=4, content=chessboard):name=tChess
Texture2D tChess;
//TEST_INPUT: Texture2D(size=8, content=gradient):name=tGrad
Texture2D tGrad;

//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

uint byteOf(float v) { return uint(round(v * 255.0)); }

[numthreads(16, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    int x = int(id.x % 4);
    int y = int(id.x / 4);
    float4 zero = tZero.Load(int3(x, y, 0));
    float4 one = tOne.Load(int3(x, y, 0));
    float4 chess = tChess.Load(int3(x, y, 0));
    float4 grad = tGrad.Load(int3(x * 2 + 1, y * 2, 0));
    outputBuffer[id.x * 4 + 0] = byteOf(zero.x) + byteOf(zero.w) * 1000 + byteOf(one.y) * 1000000;
    outputBuffer[id.x * 4 + 1] = byteOf(chess.r) + byteOf(chess.g) * 1000 + byteOf(chess.a) * 1000000;
    outputBuffer[id.x * 4 + 2] = byteOf(grad.r) + byteOf(grad.g) * 256 + byteOf(grad.b) * 65536;
    outputBuffer[id.x * 4 + 3] = byteOf(grad.a);
}
