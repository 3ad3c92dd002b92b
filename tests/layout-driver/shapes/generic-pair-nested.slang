// Generic structs nested in each other.
struct Pair<T, U> { T first; U second; };
ParameterBlock<Pair<Pair<float, float2>, Pair<float3, int> > > gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = gShape.first.first + gShape.first.second.y + gShape.second.first.z + float(gShape.second.second);
}
