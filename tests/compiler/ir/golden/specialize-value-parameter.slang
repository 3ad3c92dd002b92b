//FACETC-ARGS: -entry computeMain -specialize 4
// A compute entry point generic in a value: N folds into the loop bound and the array size.
RWStructuredBuffer<float> outputBuffer;

float sumFirst<let N : int>(float values[N]) {
    float s = 0;
    [unroll] for (int i = 0; i < N; i++) s += values[i];
    return s;
}

[numthreads(4, 1, 1)]
void computeMain<let N : int>(uint3 id : SV_DispatchThreadID) {
    float values[N];
    for (int i = 0; i < N; i++) values[i] = float(i + id.x);
    outputBuffer[id.x] = sumFirst<N>(values);
}
