// row_major and column_major struct fields read from a structured buffer: the same twelve words are the rows
// of a row_major float2x3 ... and the columns of a column_major one.
//TEST_INPUT:ubuffer(data=[1.0 2.0 3.0 0.0 4.0 5.0 6.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 0.0 0.0], stride=64):name=inputs
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
struct Mats {
    row_major float2x3 r;     // 2 rows of float3 (16-byte aligned in std430): words 0..7
    column_major float2x3 c;  // 3 columns of float2: words 8..13
};
StructuredBuffer<Mats> inputs;
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Mats m = inputs[0];
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) {
            outputBuffer[i * 3 + j] = int(m.r[i][j]);
            outputBuffer[6 + i * 3 + j] = int(inputs[0].c[i][j]);
        }
}
