// `S(a, b)` for a struct without constructors: its memberwise initializer, members in order, the rest from
// their defaults; `S(s)` copies, `Wrap(s)` of a struct whose first member is an S initializes that member.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Point {
    int x;
    int y = 9;
    float w = 0.25;
};

struct Wrap {
    Point p;
    int n = 2;
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Point p = Point(1, 2, 2.0);
    Point q = Point(3);
    Point r = Point(q);
    outputBuffer[0] = p.x * 100 + p.y * 10 + int(p.w);
    outputBuffer[1] = q.x * 100 + q.y;
    outputBuffer[2] = int(q.w * 8.0);
    outputBuffer[3] = r.x + r.y;
    outputBuffer[4] = Point(4, 5).y + Point(6).x;
    Wrap w = Wrap(q);
    outputBuffer[5] = w.p.x * 100 + w.p.y * 10 + w.n;
}
