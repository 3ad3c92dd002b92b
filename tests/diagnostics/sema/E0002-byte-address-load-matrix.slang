// A typed byte-address load of a matrix: its natural layout is not translated, so it is a located error.
RWByteAddressBuffer buffer;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain() {
    float2x2 m = buffer.Load<float2x2>(0);
    outputBuffer[0] = m[0][0];
}
