// Trailing commas where HLSL allows them: initializer lists (arrays, structs, nested, vectors and matrices
// from lists) and enum case lists.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

enum Dir { North, East, South, West, };
struct Pair { int a; int b; };
struct Nest { Pair p; int arr[2]; };
static const int kTable[4] = { 5, 6, 7, 8, };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int arr[3] = { 1, 2, 3, };
    Pair p = { 10, 20, };
    Nest n = { { 1, 2, }, { 3, 4, }, };
    float3 v = { 1, 2, 3, };
    float2x2 m = { 1, 2, 3, 4, };
    outputBuffer[0] = arr[0] + arr[1] + arr[2];
    outputBuffer[1] = p.a + p.b;
    outputBuffer[2] = n.p.a * 1000 + n.p.b * 100 + n.arr[0] * 10 + n.arr[1];
    outputBuffer[3] = int(v.x + v.y * 10 + v.z * 100);
    outputBuffer[4] = int(m[1][0] * 10 + m[0][1]);
    outputBuffer[5] = int(West) * 10 + int(Dir::East);
    outputBuffer[6] = kTable[3] - kTable[0];
}
