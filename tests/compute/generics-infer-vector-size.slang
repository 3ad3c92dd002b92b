// A generic value parameter inferred from a vector argument's size (`vector<float, N>`), for sizes 2 to 4,
// with N used in the body and in the result type.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

float total<let N : int>(vector<float, N> v) {
    float s = 0;
    for (int i = 0; i < N; ++i) s += v[i];
    return s;
}

int size<let N : int>(vector<int, N> v) { return N; }

vector<float, N> doubled<let N : int>(vector<float, N> v) { return v * 2.0; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = int(total(float2(1, 2)));
    outputBuffer[1] = int(total(float3(1, 2, 3)));
    outputBuffer[2] = int(total(float4(1, 2, 3, 4)));
    outputBuffer[3] = size(int3(0, 0, 0)) * 10 + size(int2(0, 0));
    float3 d = doubled(float3(1, 2, 3));
    outputBuffer[4] = int(d.x + d.y * 10 + d.z * 100);
}
