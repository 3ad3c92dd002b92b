// A ParameterBlock as a uniform parameter of the entry point.
//TEST_INPUT: set params = new Params{ 7, out ubuffer(data=[0 0 0 0], stride=4) }
struct Params {
    int step;
    RWStructuredBuffer<int> output;
};

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID, uniform ParameterBlock<Params> params) {
    params.output[dispatchThreadID.x] = int(dispatchThreadID.x) * params.step + 1;
}
