// Writing row_major and column_major struct fields of a RW structured buffer: whole matrices, single elements
// (=, +=, ++) and matrix swizzles; the words show each layout's order.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=64):out,name=outputBuffer
struct Mats {
    row_major float2x3 r;
    column_major float2x3 c;
};
RWStructuredBuffer<Mats> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float2x3 m = float2x3(1, 2, 3, 4, 5, 6);
    outputBuffer[0].r = m;
    outputBuffer[0].c = m;
    outputBuffer[0].c[0][2] = 30;
    outputBuffer[0].c[1][0] += 40;
    outputBuffer[0].c._m11++;
    outputBuffer[0].r._m12 = 60;
    Mats local = outputBuffer[0];
    local.c[0][0] = local.c[0][0] + local.r[0][0] * 10;
    local.c += float2x3(0, 0, 0, 0, 0, 100);
    outputBuffer[0].c[0][0] = local.c[0][0];
    outputBuffer[0].c[1][2] = local.c[1][2];
}
