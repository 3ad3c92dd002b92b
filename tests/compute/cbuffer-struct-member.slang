// A struct member in a cbuffer is 16-aligned and the member after it starts after its rounded size.
//   first@0  inner.x@16  inner.y@20  last@32
//TEST_INPUT:cbuffer(data=[11 0 0 0  22 33 0 0  44 0 0 0]):name=Params
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct Inner {
    int x;
    int y;
};
cbuffer Params {
    int first;
    Inner inner;
    int last;
};
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = first;
    outputBuffer[1] = inner.x;
    outputBuffer[2] = inner.y;
    outputBuffer[3] = last;
}
