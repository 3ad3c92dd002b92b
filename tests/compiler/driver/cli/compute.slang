// A compute kernel with a warning (a #warning directive) for the warning options.
#warning "facetc cli test"
RWStructuredBuffer<float> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    outputBuffer[id.x] = float(id.x) * 2.0;
}
