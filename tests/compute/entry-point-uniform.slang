// A `uniform` parameter of the entry point joins the implicit block after the globals.
//TEST_INPUT:uniform(data=[5]):name=scale
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID, uniform int scale) {
    outputBuffer[dispatchThreadID.x] = int(dispatchThreadID.x) * scale;
}
