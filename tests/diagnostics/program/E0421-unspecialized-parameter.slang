//FACETC-ARGS: -target glsl-gl -entry computeMain
// An interface-typed global, a type_param and an interface-typed uniform entry parameter compiled for a
// target without specialization arguments: each is named.
interface ILight { static float power(); }
interface IMaterial { float albedo(); }
type_param L : ILight;
IMaterial gMaterial;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uniform IMaterial second) {
    outputBuffer[0] = L.power() + gMaterial.albedo() + second.albedo();
}
