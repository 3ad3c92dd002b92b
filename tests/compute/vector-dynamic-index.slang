// Indexing a local vector and a matrix row with a value known only at run time.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    int4 v = int4(10, 20, 30, 40);
    v[i] += 1;
    float2x4 m = float2x4(1, 2, 3, 4, 5, 6, 7, 8);
    outputBuffer[i] = v[i] + int(m[1][i]) * 100 + int(m[i % 2][3 - i]) * 1000;
}
