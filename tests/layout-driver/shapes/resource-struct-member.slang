// docs/layout.md's example: a member struct made only of resources moves nothing (b at 4).
struct Mat { Texture2D t; SamplerState s; };
struct S { float a; Mat m; float b; float3 c; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = gShape.a + gShape.m.t.SampleLevel(gShape.m.s, float2(0.5, 0.5), 0).y + gShape.b + gShape.c.z;
}
