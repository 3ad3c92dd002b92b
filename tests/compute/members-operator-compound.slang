// Compound assignment on a struct: `+=` through `operator+` (a = a + b), and a declared `operator*=`
// with an inout first parameter.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Vec2i { int x; int y; };
Vec2i operator+(Vec2i a, Vec2i b) { Vec2i r; r.x = a.x + b.x; r.y = a.y + b.y; return r; }
Vec2i operator-(Vec2i a, int s) { Vec2i r; r.x = a.x - s; r.y = a.y - s; return r; }
void operator*=(inout Vec2i a, int s) { a.x *= s; a.y = a.y * s + 1; }

struct Holder { Vec2i items[2]; };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Vec2i a = { 1, 2 };
    Vec2i b = { 10, 20 };
    a += b;
    a += a;
    outputBuffer[0] = a.x * 1000 + a.y;
    a -= 3;
    outputBuffer[1] = a.x * 1000 + a.y;
    a *= 2;
    outputBuffer[2] = a.x * 1000 + a.y;
    Holder h;
    h.items[0] = b;
    h.items[1] = b;
    h.items[1] += b;
    h.items[0] *= 3;
    outputBuffer[3] = h.items[1].x + h.items[1].y;
    outputBuffer[4] = h.items[0].x + h.items[0].y;
}
