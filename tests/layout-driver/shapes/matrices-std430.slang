// Matrices in a storage buffer: float2x2 has matrix stride 8 in std430, float2x3 keeps 16.
struct S { float2x2 m; float2x3 n; float3x2 p; float c; };
StructuredBuffer<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    S s = gShape[id.x];
    gOut[id.x] = s.m[1].y + s.n[1].z + s.p[2].y + s.c;
}
