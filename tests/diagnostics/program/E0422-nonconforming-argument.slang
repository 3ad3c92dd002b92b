//FACETC-ARGS: -target glsl-gl -entry computeMain -specialize Brick,Sun
// The arguments are in Slang's order (the global parameters in declaration order): Brick is no ILight.
interface ILight { float power(); }
interface IMaterial { float albedo(); }
struct Sun : ILight { float p; float power() { return p; } }
struct Brick : IMaterial { float a; float albedo() { return a; } }
ParameterBlock<ILight> gLight;
IMaterial gMaterial;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain() {
    outputBuffer[0] = gLight.power() + gMaterial.albedo();
}
