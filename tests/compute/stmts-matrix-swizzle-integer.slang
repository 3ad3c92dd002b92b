// Matrix element swizzles on integer and unsigned matrices (arrays of rows in GLSL): reads of one and several
// elements, writes of several, compound assignment of one.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int3x2 m = int3x2(1, 2, 3, 4, 5, 6);
    outputBuffer[0] = m._m21 * 10 + m._12;
    int3 col = m._11_21_31;
    outputBuffer[1] = col.x * 100 + col.y * 10 + col.z;
    m._m00_m20 = int2(-7, 9);
    outputBuffer[2] = m[0][0] * 10 + m[2][0];
    uint2x2 u = uint2x2(1, 2, 3, 4);
    u._22 *= 5u;
    u._m01_m10 = u._m10_m01;
    outputBuffer[3] = int(u[1][1]);
    outputBuffer[4] = int(u[0][1] * 10 + u[1][0]);
    outputBuffer[5] = m._m11;
}
