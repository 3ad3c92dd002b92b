// Reading swizzles: reordering, repeating, xyzw and rgba sets, a swizzle of a swizzle, a scalar's .xxx.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int4 v = int4(1, 2, 3, 4);
    int4 r = v.wzyx;
    int4 rep = v.xxyy;
    int3 c = v.bgr;
    int2 ss = v.zyx.yx;
    int s = 9;
    int3 sp = s.xxx;
    outputBuffer[0] = r.x; outputBuffer[1] = r.w;
    outputBuffer[2] = rep.y; outputBuffer[3] = rep.z;
    outputBuffer[4] = c.x; outputBuffer[5] = c.z;
    outputBuffer[6] = ss.x; outputBuffer[7] = ss.y;
    outputBuffer[8] = sp.y;
    outputBuffer[9] = v.a * 10 + v.r;
    outputBuffer[10] = v.x * v.z + v.y * v.w;
    outputBuffer[11] = (v.yzw + v.xxx).z;
}
