// Two stages for facetc's command-line tests: a vertex and a fragment entry with [shader] attributes.
struct VsOut { float4 position : SV_Position; float3 color : COLOR; };

[shader("vertex")]
VsOut vsMain(uint id : SV_VertexID) {
    VsOut o;
    o.position = float4(float(id & 1u), float(id >> 1u), 0.0, 1.0);
    o.color = float3(1.0, 0.5, 0.25);
    return o;
}

[shader("pixel")]
float4 fsMain(VsOut input) : SV_Target {
    return float4(input.color * SCALE, 1.0);
}
