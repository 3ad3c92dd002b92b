// A module that mentions the ray-tracing declarations compiles and runs when its entry point reaches none of
// the ray-tracing operations: the acceleration structure, TraceRay and RayQuery stay in unreached functions,
// while the kernel uses the RAY_FLAG_* constants and the RayDesc struct as plain values.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RaytracingAccelerationStructure scene;
RWStructuredBuffer<uint> outputBuffer;

struct Payload {
    float hitT;
};

float traceShadow(RayDesc ray) {
    Payload p = { -1.0 };
    TraceRay(scene, RAY_FLAG_ACCEPT_FIRST_HIT_AND_END_SEARCH, 0xFF, 0, 1, 0, ray, p);
    return p.hitT;
}

bool occluded(RayDesc ray) {
    RayQuery<RAY_FLAG_NONE> q;
    q.TraceRayInline(scene, RAY_FLAG_NONE, 0xFF, ray);
    q.Proceed();
    return q.CommittedStatus() != COMMITTED_NOTHING;
}

RayDesc makeRay(float3 origin, float3 direction) {
    RayDesc r;
    r.Origin = origin;
    r.TMin = 0.5;
    r.Direction = direction;
    r.TMax = 10.0;
    return r;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    RayDesc r = makeRay(float3(1.0, 2.0, 3.0), float3(0.0, 0.0, -1.0));
    outputBuffer[0] = RAY_FLAG_FORCE_OPAQUE | RAY_FLAG_CULL_BACK_FACING_TRIANGLES | RAY_FLAG_SKIP_PROCEDURAL_PRIMITIVES;
    outputBuffer[1] = uint((r.Origin + r.Direction * r.TMax).z * -1.0);
    outputBuffer[2] = uint(r.TMin * 4.0);
    outputBuffer[3] = HIT_KIND_TRIANGLE_BACK_FACE;
    outputBuffer[4] = RAY_FLAG_ACCEPT_FIRST_HIT_AND_END_SEARCH + RAY_FLAG_CULL_NON_OPAQUE;
}
