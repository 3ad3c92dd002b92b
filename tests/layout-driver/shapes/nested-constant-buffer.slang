// A ConstantBuffer<U> inside a ParameterBlock: the block's own data and U's data are two uniform buffers.
struct Tuning { float exposure; float3 tint; float gamma; };
struct S { float4 base; ConstantBuffer<Tuning> tuning; float scale; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = gShape.base.x + gShape.scale + gShape.tuning.exposure + gShape.tuning.tint.y + gShape.tuning.gamma;
}
