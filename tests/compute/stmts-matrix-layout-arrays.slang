// Arrays of column_major matrices in a struct: each element stored column by column, read whole (`m[i]`),
// by element (`m[i][r][c]`) and by swizzle, written whole, by element and by `+=`; a row_major array beside it.
//TEST_INPUT:ubuffer(data=[1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0], stride=64):out,name=mats
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
struct Mats {
    column_major float2x2 c[2];
    row_major float2x2 r[2];
};
RWStructuredBuffer<Mats> mats;
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float2x2 c1 = mats[0].c[1];  // words 4..7 as columns: (5, 6), (7, 8)
    float2x2 r1 = mats[0].r[1];  // words 12..15 as rows
    outputBuffer[0] = int(c1[0][0] * 1000 + c1[0][1] * 100 + c1[1][0] * 10 + c1[1][1]);
    outputBuffer[1] = int(r1[0][0] * 1000 + r1[0][1] * 100 + r1[1][0] * 10 + r1[1][1]);
    outputBuffer[2] = int(mats[0].c[0][1][0]);  // c[0] = columns (1, 2), (3, 4): row 1, column 0 is 2
    outputBuffer[3] = int(mats[0].c[0]._m01_m10.x * 10 + mats[0].c[0]._m01_m10.y);
    int i = 1;
    mats[0].c[i] = float2x2(10, 20, 30, 40);
    mats[0].c[0][0][1] = 50;
    mats[0].c[0] += float2x2(1, 1, 1, 1);
    outputBuffer[4] = int(mats[0].c[1][1][0]);
    outputBuffer[5] = int(mats[0].c[0][0][1]);
}
