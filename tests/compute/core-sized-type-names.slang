// The sized type names: int32_t, uint32_t, float32_t, float64_t with vector and matrix forms.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int32_t a = -5;
    uint32_t b = 7u;
    float32_t c = 2.5;
    float32_t3 v = float32_t3(1, 2, 3);
    int32_t2 w = int32_t2(10, 20);
    uint32_t4 u = uint32_t4(1, 2, 3, 4);
    float32_t2x2 m = float32_t2x2(1, 2, 3, 4);
    float64_t d = 0.5;
    outputBuffer[0] = a + int(b);
    outputBuffer[1] = int(c * 2);
    outputBuffer[2] = int(v.x + v.y + v.z);
    outputBuffer[3] = w.x * w.y;
    outputBuffer[4] = int(u.x + u.w);
    outputBuffer[5] = int(mul(m, float32_t2(1, 1)).y);
    outputBuffer[6] = int(d * 8);
    float2x3 n = float32_t2x3(1, 2, 3, 4, 5, 6);
    outputBuffer[7] = int(n[1][2]);
}
