// Edge case: a texture and a sampler between data fields take no bytes, so b is at 4.
struct S { float a; Texture2D t; SamplerState s; float b; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = gShape.a + gShape.t.SampleLevel(gShape.s, float2(0.5, 0.5), 0).x + gShape.b;
}
