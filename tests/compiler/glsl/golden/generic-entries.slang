//FACETC-ARGS: -entry vsMain -stage vertex -entry fsMain -stage fragment -specialize Half,Twice,3
// Two generic entry points in one program: vsMain takes the first specialization argument, fsMain the next
// two (Slang's order), through facetc and through the API alike (FacetcMatchesSessionTest).
interface IShade { float3 shade(float3 c); };
struct Half : IShade { float3 shade(float3 c) { return c * 0.5; } };
struct Twice : IShade { float3 shade(float3 c) { return c * 2.0; } };

struct VsOut { float4 position : SV_Position; float3 color : COLOR; };

[shader("vertex")]
VsOut vsMain<V : IShade>(uint id : SV_VertexID) {
    V v;
    VsOut o;
    o.position = float4(float(id), 0.0, 0.0, 1.0);
    o.color = v.shade(float3(1.0, 1.0, 1.0));
    return o;
}

[shader("fragment")]
float4 fsMain<F : IShade, let N : int>(VsOut input) : SV_Target {
    F f;
    return float4(f.shade(input.color) * float(N), 1.0);
}
