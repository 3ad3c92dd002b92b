//FACETC-ARGS: -entry vsMain -stage vertex -entry fsMain -stage fragment
// System values beyond the common ones. Vertex: SV_VertexID / SV_InstanceID without the draw's bases (Slang's
// meaning; raw gl_VertexIndex / gl_InstanceIndex minus gl_BaseVertexARB / gl_BaseInstanceARB on Vulkan, GL's
// gl_VertexID / gl_InstanceID), SV_ClipDistance (a float2: gl_ClipDistance[2]) and SV_CullDistance (a
// float: gl_CullDistance[1]). Fragment: SV_PrimitiveID, SV_SampleIndex, SV_Coverage in and out
// (gl_SampleMaskIn[0] / gl_SampleMask[0]), SV_IsFrontFace, the clip distances read back, and
// SV_DepthGreaterEqual (gl_FragDepth with a depth_greater layout).
struct VsOut {
    float4 position : SV_Position;
    float2 clip : SV_ClipDistance;
    float cull : SV_CullDistance;
    nointerpolation uint id : VERTEX_ID;
};

[shader("vertex")]
VsOut vsMain(float3 position : POSITION, uint vertex : SV_VertexID, uint instance : SV_InstanceID) {
    VsOut o;
    o.position = float4(position, 1.0);
    o.clip = float2(position.x + 1.0, 1.0 - position.x);
    o.cull = position.y + 2.0;
    o.id = vertex * 16 + instance;
    return o;
}

struct FsIn {
    float4 position : SV_Position;
    float2 clip : SV_ClipDistance;
    nointerpolation uint id : VERTEX_ID;
};
struct FsOut {
    float4 color : SV_Target;
    float depth : SV_DepthGreaterEqual;
    uint mask : SV_Coverage;
};

[shader("fragment")]
FsOut fsMain(FsIn v, uint primitive : SV_PrimitiveID, uint sample : SV_SampleIndex, uint coverage : SV_Coverage,
             bool front : SV_IsFrontFace) {
    FsOut o;
    o.color = float4(float(primitive), float(sample), v.clip.x + v.clip.y, front ? 1.0 : 0.0);
    o.depth = v.position.z + float(v.id & 1) * 0.25;
    o.mask = coverage & 1u;
    return o;
}
