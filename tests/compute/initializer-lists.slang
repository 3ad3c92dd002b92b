// Initializer lists for structs, arrays, nested structs and arrays of structs, and vectors inside them.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Pair { int a; int b; };
struct Entry { Pair p; int2 v; };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Pair p = { 1, 2 };
    int arr[4] = { 10, 20, 30, 40 };
    Entry e = { { 3, 4 }, int2(5, 6) };
    Pair list[2] = { { 7, 8 }, { 9, 11 } };
    outputBuffer[0] = p.a + p.b;
    outputBuffer[1] = arr[2];
    outputBuffer[2] = e.p.b;
    outputBuffer[3] = e.v.y;
    outputBuffer[4] = list[1].a;
    outputBuffer[5] = list[0].b + list[1].b;
    int implicitSize[] = { 1, 2, 3 };
    outputBuffer[6] = implicitSize[2];
    float3 f = { 1.0, 2.0, 3.0 };
    outputBuffer[7] = int(f.z);
}
