// A larger block: 16 float4s then a scalar at 256.
struct S { float4 colors[16]; float b; uint2 c; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.b + float(gShape.c.y);
    for (int i = 0; i < 16; ++i) sum += gShape.colors[i].w;
    gOut[id.x] = sum;
}
