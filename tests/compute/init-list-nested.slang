// Initializer lists for nested structs: member by member with nested lists, read flat C style when the
// elements do not match the members (`Outer o = {1, 2, 3}`), defaults for what is left out at any level.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Inner { int x; int y = 8; };
struct Outer { Inner i; Inner j; int k = 6; };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Outer a = { { 1, 2 }, { 3, 4 }, 5 };
    Outer b = { { 1 }, { 3 } };
    Outer c = { 1, 2, 3 };
    Inner d = { 7 };
    Outer e = { d };
    outputBuffer[0] = a.i.x * 1000 + a.i.y * 100 + a.j.x * 10 + a.j.y;
    outputBuffer[1] = a.k;
    outputBuffer[2] = b.i.x * 1000 + b.i.y * 100 + b.j.x * 10 + b.j.y;
    outputBuffer[3] = b.k;
    outputBuffer[4] = c.i.x * 1000 + c.i.y * 100 + c.j.x * 10 + c.j.y;
    outputBuffer[5] = c.k;
    outputBuffer[6] = e.i.x * 1000 + e.i.y * 100 + e.j.x * 10 + e.j.y;
    outputBuffer[7] = e.k;
}
