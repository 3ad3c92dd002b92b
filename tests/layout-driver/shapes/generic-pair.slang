// A generic struct instantiated: Pair<float3, float> packs the float into the float3's row.
struct Pair<T, U> { T first; U second; };
ParameterBlock<Pair<float3, float> > gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) { gOut[id.x] = gShape.first.z + gShape.second; }
