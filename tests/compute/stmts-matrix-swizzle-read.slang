// Matrix element swizzles read: zero-based `_mRC` and one-based `_RC`, one element and several (a vector), on
// square and non-square matrices, locals and a buffer's matrix.
//TEST_INPUT:ubuffer(data=[1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0], stride=48):name=mats
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
struct Holder { row_major float3x4 m; };
StructuredBuffer<Holder> mats;
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float3x3 m = float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9);
    outputBuffer[0] = int(m._m00);
    outputBuffer[1] = int(m._m12);
    outputBuffer[2] = int(m._11 * 10 + m._33);
    float2 two = m._m01_m20;
    outputBuffer[3] = int(two.x * 10 + two.y);
    float3 diag = m._11_22_33;
    outputBuffer[4] = int(diag.x * 100 + diag.y * 10 + diag.z);
    float4 four = m._m22_m21_m20_m00;
    outputBuffer[5] = int(four.x * 1000 + four.y * 100 + four.z * 10 + four.w);
    int2x3 im = int2x3(1, -2, 3, -4, 5, -6);
    outputBuffer[6] = im._m11 + im._23 * 10;
    float3x4 b = mats[0].m;
    outputBuffer[7] = int(b._m03 + b._m23 * 100);
    outputBuffer[8] = int(mats[0].m._m13_m21.x * 10 + mats[0].m._m13_m21.y);
    outputBuffer[9] = int(dot(m._m00_m11, float2(1, 1)));
}
