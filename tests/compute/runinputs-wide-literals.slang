// Numbers in the object form fill a field at its own width: a double takes the literal at double precision
// (0.1 is the double nearest 0.1, not a float widened), an int64_t takes a 64-bit integer, negative ones
// sign-extended; a double2 takes its components 8 bytes apart.
struct Wide
{
    double d;
    int64_t big;
    int64_t negative;
    double2 pair;
    int small;
};

//TEST_INPUT: set gWide = new Wide{ 0.1, 0x100000002, -3, { 1.5, -2.25 }, 9 }
ConstantBuffer<Wide> gWide;

//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    outputBuffer[0] = uint(gWide.d * 1000000000.0);  // 100000000 from the double 0.1; a widened float gives more
    outputBuffer[1] = uint(gWide.d * 10.0 + 0.5);
    outputBuffer[2] = uint(gWide.big & 0xFFFFFFFF);
    outputBuffer[3] = uint(gWide.big >> 32);
    outputBuffer[4] = uint(gWide.negative & 0xFFFFFFFF);
    outputBuffer[5] = uint((gWide.negative >> 32) & 0xFFFFFFFF);
    outputBuffer[6] = uint(int(gWide.pair.x * 4.0));
    outputBuffer[7] = uint(int(gWide.pair.y * 4.0));
    outputBuffer[8] = uint(gWide.small);
    outputBuffer[9] = uint(gWide.d * 100.0 + 0.5);
    outputBuffer[10] = gWide.negative < 0 ? 1u : 0u;
    outputBuffer[11] = uint(gWide.big / 2);
}
