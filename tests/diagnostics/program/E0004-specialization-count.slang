//FACETC-ARGS: -target glsl-gl -entry computeMain -specialize Sun
// Two global specialization parameters, one argument: the count names the globals and each entry point.
interface ILight { float power(); }
struct Sun : ILight { float p; float power() { return p; } }
ILight gKey;
ILight gFill;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain() {
    outputBuffer[0] = gKey.power() + gFill.power();
}
