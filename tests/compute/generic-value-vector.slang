// A generic value parameter as a vector dimension: vector<float, N> for N = 2, 3, 4.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

float maxComponent<let N : int>(vector<float, N> v) {
    float m = v[0];
    for (int i = 1; i < N; ++i) m = max(m, v[i]);
    return m;
}

vector<float, N> scaled<let N : int>(vector<float, N> v, float s) { return v * s; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = maxComponent(float2(3, -1));
    outputBuffer[1] = maxComponent(float3(1, 7, 2));
    outputBuffer[2] = maxComponent<4>(float4(-1, -2, -0.5, -4));
    outputBuffer[3] = scaled(float3(1, 2, 3), 0.5).z;
}
