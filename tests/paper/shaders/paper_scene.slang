// The vertex stage that feeds the paper's forwardPass (listing 3): a full-screen triangle whose surface is
// the plane z = 0 seen from above, with uv across the screen. Its outputs are forwardPass's input, field for
// field (SurfaceGeometry), so the two stages link on both APIs.
import bxdf;          // SurfaceGeometry
import forward_pass;  // gCamera

struct VertexOutput {
    float4 position : SV_Position;
    SurfaceGeometry geom;
};

[shader("vertex")]
VertexOutput paperVertex(uint vertexId : SV_VertexID) {
    float2 p = float2(float((vertexId & 1) * 4) - 1.0, float((vertexId & 2) * 2) - 1.0);
    VertexOutput o;
    o.position = mul(gCamera.viewProj, float4(p, 0.0, 1.0));
    o.geom.position = float3(p * 2.0, 0.0);
    o.geom.normal = float3(0.0, 0.0, 1.0);
    o.geom.uv = p * 0.5 + 0.5;
    return o;
}
