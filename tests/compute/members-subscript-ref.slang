// A `ref` accessor: the subscript is the variable it returns, so members of the element can be written,
// compound-assigned and passed as out arguments.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Point { int x; int y; };

struct Points {
    Point items[3];
    __subscript(int i) -> Point {
        ref { return items[i]; }
    }
};

void setTo(out int target, int value) { target = value; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Points ps;
    for (int i = 0; i < 3; i++) { ps.items[i].x = i; ps.items[i].y = 10 * i; }
    ps[1].x = 42;
    ps[2].y += 5;
    ps[0].x++;
    setTo(ps[0].y, 99);
    Point p = { 7, 8 };
    ps[2] = p;
    outputBuffer[0] = ps[1].x;
    outputBuffer[1] = ps[1].y;
    outputBuffer[2] = ps[0].x;
    outputBuffer[3] = ps[0].y;
    outputBuffer[4] = ps[2].x * 100 + ps[2].y;
    outputBuffer[5] = ps.items[1].x;
}
