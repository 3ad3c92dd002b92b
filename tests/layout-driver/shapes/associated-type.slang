// A field of associated type M.Params, resolved for M = Glossy (Glossy.Params is a nested struct).
interface IMaterial {
    associatedtype Params;
    float weight();
};
struct Glossy : IMaterial {
    struct Params { float3 tint; float roughness; };
    float gloss;
    float weight() { return gloss; }
};
struct Stack<M : IMaterial> {
    M material;
    M.Params params;
    float2 uv;
};
ParameterBlock<Stack<Glossy> > gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = gShape.material.weight() + gShape.params.tint.x + gShape.params.roughness + gShape.uv.y;
}
