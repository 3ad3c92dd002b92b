// Vector constructors from scalars, smaller vectors and a broadcast scalar; int vectors too.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int2 xy = int2(1, 2);
    int4 a = int4(xy, 3, 4);
    int4 b = int4(5, xy, 6);
    int4 c = int4(int3(7, 8, 9), 10);
    int3 d = int3(11, int2(12, 13));
    int4 e = int4(xy, xy + 20);
    int4 all = a + b * 0 + c * 0 + int4(d, 0) * 0 + e * 0;
    outputBuffer[0] = all.x; outputBuffer[1] = all.w;
    outputBuffer[2] = b.y; outputBuffer[3] = b.w;
    outputBuffer[4] = c.z; outputBuffer[5] = c.w;
    outputBuffer[6] = d.x; outputBuffer[7] = d.z;
    outputBuffer[8] = e.z; outputBuffer[9] = e.w;
    int3 splat = 5;
    outputBuffer[10] = splat.x + splat.y + splat.z;
    outputBuffer[11] = a.x + a.y + a.z + a.w;
}
