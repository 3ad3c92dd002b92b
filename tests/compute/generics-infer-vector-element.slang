// `vector<T, N>` with a generic element type: T and N inferred from float3, int2 and from a vector inside
// another generic; elements read, written and passed on as T.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Wrap<V> { V value; };

T last<T, let N : int>(vector<T, N> v) { return v[N - 1]; }
vector<T, N> swapEnds<T, let N : int>(vector<T, N> v) {
    vector<T, N> r = v;
    T first = v[0];
    r[0] = v[N - 1];
    r[N - 1] = first;
    return r;
}
int wrappedSize<T, let N : int>(Wrap<vector<T, N> > w) { return N; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = int(last(float3(1, 2, 3))) * 10 + last(int2(4, 5));
    int4 s = swapEnds(int4(1, 2, 3, 4));
    outputBuffer[1] = s.x * 1000 + s.y * 100 + s.z * 10 + s.w;
    Wrap<uint3> w;
    outputBuffer[2] = wrappedSize(w);
    float2 f = swapEnds(float2(7, 8));
    outputBuffer[3] = int(f.x * 10 + f.y);
}
