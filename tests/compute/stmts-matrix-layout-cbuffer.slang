// row_major and column_major cbuffer members and struct fields of a ConstantBuffer: the same words read as rows
// and as columns (std140: each row or column vector 16 bytes apart).
//TEST_INPUT:cbuffer(data=[1.0 2.0 0.0 0.0 3.0 4.0 0.0 0.0 5.0 6.0 0.0 0.0 7.0 8.0 0.0 0.0]):name=Params
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
cbuffer Params {
    row_major float2x2 rows;     // words 0..7: rows (1, 2), (3, 4)
    column_major float2x2 cols;  // words 8..15: columns (5, 6), (7, 8)
};
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) {
            outputBuffer[r * 2 + c] = int(rows[r][c]);
            outputBuffer[4 + r * 2 + c] = int(cols[r][c]);
        }
}
