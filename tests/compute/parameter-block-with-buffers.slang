// A ParameterBlock whose struct holds buffers and plain data: every field comes from `new Holder{...}`, and
// the output buffer inside the block is the one printed.
//TEST_INPUT: set gHolder = new Holder{ ubuffer(data=[1 2 3 4], stride=4), 3, out ubuffer(data=[0 0 0 0], stride=4) }
struct Holder {
    StructuredBuffer<int> input;
    int scale;
    RWStructuredBuffer<int> output;
};
ParameterBlock<Holder> gHolder;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    gHolder.output[i] = gHolder.input[3 - i] * gHolder.scale;
}
