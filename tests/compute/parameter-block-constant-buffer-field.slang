// A ConstantBuffer<U> field inside a ParameterBlock's struct: another uniform buffer in the same block.
//TEST_INPUT: set gBlock = new Block{ cbuffer(data=[1.5 2.0 0 0]), 10, out ubuffer(data=[0 0 0 0], stride=4) }
struct Factors {
    float a;
    float b;
};
struct Block {
    ConstantBuffer<Factors> factors;
    int offset;
    RWStructuredBuffer<float> output;
};
ParameterBlock<Block> gBlock;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float i = float(dispatchThreadID.x);
    gBlock.output[dispatchThreadID.x] = i * gBlock.factors.a + gBlock.factors.b + float(gBlock.offset);
}
