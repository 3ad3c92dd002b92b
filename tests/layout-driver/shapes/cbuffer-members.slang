// A loose cbuffer: its members are the uniform buffer's top level (no wrapper struct).
cbuffer Params { float3 a; float b; float2 c[2]; float4x3 m; };
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    gOut[id.x] = a.x + b + c[0].y + c[1].x + m[3].z;
}
