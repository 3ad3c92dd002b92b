// Matrix element swizzles written: one element (=, +=, ++), several elements at once (=, *=), both numbering
// schemes, on a local, an inout parameter, a struct field and an integer matrix.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Frame { float2x2 m; };

void scaleDiagonal(inout float3x3 m, float s) { m._11_22_33 *= s; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float3x3 m = float3x3(1, 2, 3, 4, 5, 6, 7, 8, 9);
    m._m00 = 20;
    m._23 += 100;
    m._m21++;
    outputBuffer[0] = int(m[0][0]);
    outputBuffer[1] = int(m[1][2]);
    outputBuffer[2] = int(m[2][1]);
    m._m01_m10 = float2(-1, -2);
    outputBuffer[3] = int(m[0][1] * 10 + m[1][0]);
    scaleDiagonal(m, 2);
    outputBuffer[4] = int(m[0][0] + m[1][1] + m[2][2]);
    m._13_31 = m._31_13;  // a swap through the temporary
    outputBuffer[5] = int(m[0][2] * 10 + m[2][0]);
    Frame f;
    f.m = float2x2(0, 0, 0, 0);
    f.m._m10_m01 = float2(3, 4);
    outputBuffer[6] = int(f.m[1][0] * 10 + f.m[0][1]);
    int2x2 im = int2x2(1, 2, 3, 4);
    im._m00_m11 = int2(50, 60);
    im._12 -= 7;
    outputBuffer[7] = im[0][0] + im[1][1];
    outputBuffer[8] = im[0][1];
    float2x3 r = float2x3(0, 0, 0, 0, 0, 0);
    r._m00_m01_m02 = float3(1, 2, 3);
    r._21_22_23 = r._11_12_13 * 2;
    outputBuffer[9] = int(r[1][0] + r[1][1] * 10 + r[1][2] * 100);
    outputBuffer[10] = int(m._m22);
    outputBuffer[11] = int(r._m12);
}
