//FACETC-ARGS: -target glsl-gl -entry computeMain -specialize IMaterial
// An interface is not a concrete type: it cannot specialize an interface-typed parameter.
interface IMaterial { float albedo(); }
IMaterial gMaterial;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain() {
    outputBuffer[0] = gMaterial.albedo();
}
