// Two ParameterBlocks and loose globals: three blocks (Vulkan sets 0, 1, 2; GL ranges end to end).
//TEST_INPUT: set gA = new BlockA{ 100, ubuffer(data=[1 2 3 4], stride=4) }
//TEST_INPUT: set gB = new BlockB{ 2, ubuffer(data=[5 6 7 8], stride=4) }
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct BlockA {
    int base;
    StructuredBuffer<int> values;
};
struct BlockB {
    int factor;
    StructuredBuffer<int> values;
};
RWStructuredBuffer<int> outputBuffer;
ParameterBlock<BlockA> gA;
ParameterBlock<BlockB> gB;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    outputBuffer[i] = gA.base + gA.values[i] * 10 + gB.values[i] * gB.factor;
}
