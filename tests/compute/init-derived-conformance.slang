// Inherited conformances: a struct whose base conforms to an interface conforms too, with the base's methods
// as its witnesses (its own where it declares them); a requirement of a declared conformance may be
// satisfied by a method of the base.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IShape { int area(); int sides(); };
interface INamed { int id(); };

struct Rect : IShape {
    int w; int h;
    int area() { return w * h; }
    int sides() { return 4; }
};

struct Square : Rect {
    int area() { return w * w + 1000; }
};

struct Tagged : Rect, INamed {
    int tag;
    int id() { return tag; }
};

struct Plain { int k; int id() { return k * 7; } };
struct Named : Plain, INamed {};

int describe<T : IShape>(T s) { return s.area() * 10 + s.sides(); }
int ident<T : INamed>(T n) { return n.id(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Rect r; r.w = 2; r.h = 3;
    Square s; s.w = 4; s.h = 5;
    Tagged t; t.w = 1; t.h = 6; t.tag = 9;
    Named n; n.k = 3;
    outputBuffer[0] = describe(r);
    outputBuffer[1] = describe(s);
    outputBuffer[2] = describe(t);
    outputBuffer[3] = ident(t);
    outputBuffer[4] = ident(n);
}
