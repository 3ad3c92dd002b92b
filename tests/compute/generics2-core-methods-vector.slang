// The core interfaces' requirement methods on builtin vectors: arithmetic elementwise; lessThan and
// lessThanOrEquals compare the first elements and equals all of them, toFloat/toInt read the first element
// (as Slang's core module defines them for vectors).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float3 v = float3(1, 2, 3);
    float3 w = float3(4, 0.5, -2);
    float3 s = v.add(w).mul(v);
    outputBuffer[0] = int(s.x);
    outputBuffer[1] = int(s.y);
    outputBuffer[2] = int(s.z);
    int2 p = int2(7, -9);
    int2 q = int2(2, 4);
    int2 r = p.div(q).sub(q.neg());
    outputBuffer[3] = r.x * 100 + r.y;
    outputBuffer[4] = (v.lessThan(w) ? 1 : 0) | (w.lessThan(v) ? 2 : 0) | (v.equals(v) ? 4 : 0) |
                      (v.equals(float3(1, 2, 4)) ? 8 : 0) | (v.lessThanOrEquals(float3(1, 0, 0)) ? 16 : 0);
    outputBuffer[5] = int(w.toFloat() * 10);
    outputBuffer[6] = int(v.scale(0.5).z * 10);
    uint2 m = uint2(0xF0, 0x0F);
    outputBuffer[7] = int(m.shl(4).bitOr(m).y);
    outputBuffer[8] = p.toInt();
    bool2 bb = bool2(true, false);
    outputBuffer[9] = (bb.not().y ? 1 : 0) + (bb.and(bool2(true, true)).x ? 2 : 0);
}
