// Extensions of vector types: `extension<let N : int> vector<float, N>` for every size, and an extension of
// float3 alone; `this` is the vector.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

extension<let N : int> vector<float, N> {
    float total() {
        float s = 0;
        for (int i = 0; i < N; ++i) s += this[i];
        return s;
    }
    int size() { return N; }
};
extension float3 {
    float3 reversed() { return float3(this.z, this.y, this.x); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float2 a = float2(1, 2);
    float4 b = float4(1, 2, 3, 4);
    outputBuffer[0] = int(a.total()) * 100 + int(b.total());
    outputBuffer[1] = a.size() * 10 + b.size();
    float3 c = float3(1, 2, 3);
    float3 r = c.reversed();
    outputBuffer[2] = int(r.x * 100 + r.y * 10 + r.z);
    outputBuffer[3] = int(c.total());
}
