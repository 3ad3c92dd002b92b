// Writing through swizzles: a reordered pair, a single component, compound assignment to a swizzle.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int4 v = int4(0, 0, 0, 0);
    v.zx = int2(5, 7);
    v.y = 9;
    v.wy += int2(1, 1);
    int4 u = int4(1, 2, 3, 4);
    u.xyz = u.zyx;
    for (int i = 0; i < 4; ++i) {
        outputBuffer[i] = v[i];
        outputBuffer[4 + i] = u[i];
    }
}
