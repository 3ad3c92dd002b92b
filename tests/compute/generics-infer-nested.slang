// Inference through nesting: N (and T) found from a vector inside a generic struct argument, and from an
// array of vectors.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Wrap<V> { V value; };

int width<let N : int>(Wrap<vector<float, N> > w) { return N; }

float firstSum<let N : int, let M : int>(vector<float, N> rows[M]) {
    float s = 0;
    for (int i = 0; i < M; ++i) s += rows[i][0];
    return s * 10 + N;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Wrap<float3> w3;
    w3.value = float3(1, 2, 3);
    Wrap<float2> w2;
    w2.value = float2(1, 2);
    outputBuffer[0] = width(w3) * 10 + width(w2);
    float4 rows[2] = { float4(1, 0, 0, 0), float4(2, 0, 0, 0) };
    outputBuffer[1] = int(firstSum(rows));
    float2 pairs[3] = { float2(1, 1), float2(1, 1), float2(5, 1) };
    outputBuffer[2] = int(firstSum(pairs));
}
