//FACETC-ARGS: -entry csMain -stage compute -specialize 8
// A generic value parameter folded by specialization: array sizes and loop bounds become constants.
struct Window<let N : int> {
    float weights[N];
    float apply(float x) {
        float sum = 0;
        for (int i = 0; i < N; ++i) sum += weights[i] * x;
        return sum;
    }
};
RWStructuredBuffer<float> results;

[numthreads(8, 1, 1)]
void csMain<let N : int>(uint3 id : SV_DispatchThreadID) {
    Window<N> w;
    for (int i = 0; i < N; ++i) w.weights[i] = 1.0 / N;
    results[id.x] = w.apply(float(id.x));
}
