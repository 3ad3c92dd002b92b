//FACETC-ARGS: -entry vsMain -stage vertex -entry fsMain -stage fragment
// SV_ClipDistance0/1 and SV_CullDistance1: every varying of a semantic shares one gl_ClipDistance /
// gl_CullDistance, in the order of the semantic index (as DXC packs them); the fragment stage reads them back
// from the same places.
struct VsOut {
    float4 position : SV_Position;
    float2 clipB : SV_ClipDistance1;
    float clipA : SV_ClipDistance0;
    float cull[2] : SV_CullDistance1;
};

VsOut vsMain(float4 p : POSITION) {
    VsOut o;
    o.position = p;
    o.clipA = p.x;
    o.clipB = p.yz;
    o.cull[0] = p.w;
    o.cull[1] = -p.w;
    return o;
}

float4 fsMain(float2 clipB : SV_ClipDistance1, float clipA : SV_ClipDistance0) : SV_Target {
    return float4(clipA, clipB, 1.0);
}
