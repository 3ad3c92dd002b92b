// ParameterBlock of a generic struct applied to concrete types: Pair<int, float4>, std140 (second at 16).
//TEST_INPUT: set gPair = new Pair<int, float4>{ 3, { 1.0, 2.0, 3.0, 4.0 } }
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct Pair<A, B> {
    A first;
    B second;
};
ParameterBlock<Pair<int, float4> > gPair;
RWStructuredBuffer<float> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[dispatchThreadID.x] = gPair.second[dispatchThreadID.x] * float(gPair.first);
}
