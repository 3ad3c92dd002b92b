//REFLECT-ENTRY: computeMain compute
// std140 corner cases in one block: a float after a float3 fills its padding, scalar arrays take 16 bytes per
// element, matrices (row-major by default) take 16 bytes per stored row, nested structs and arrays of them
// start on 16 bytes, a bool is 4 bytes. (half is refused by the GLSL targets: docs/glsl-targets.md.)
struct Inner {
    float a;
    float3 b;
};

struct Shapes {
    float3 position;
    float radius;
    float weights[3];
    float4x4 transform;
    float3x3 normalMatrix;
    column_major float2x3 columns;
    Inner inner;
    Inner inners[2];
    bool enabled;
    int2 cell;
};

ParameterBlock<Shapes> gShapes;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain() {
    outputBuffer[0] = gShapes.radius + gShapes.weights[2] + gShapes.inners[1].b.z + gShapes.transform[3][3];
}
