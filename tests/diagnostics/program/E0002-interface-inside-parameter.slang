//FACETC-ARGS: -target glsl-gl -entry computeMain
// Interfaces inside a shader parameter (a struct field in a block, an array, a cbuffer member) are not
// specialization parameters yet: each is a located error, not a layout failure.
interface ILight { float power(); }
struct Scene { ILight light; float x; }
ParameterBlock<Scene> gScene;
ILight gArr[2];
cbuffer C { ILight inC; }
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain() {
    outputBuffer[0] = gScene.x;
}
