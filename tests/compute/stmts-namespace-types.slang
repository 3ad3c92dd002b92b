// Types declared in namespaces, named with `::` and `.` in declarations, parameters, results, casts and
// constructor calls.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

namespace Geo {
    struct Point {
        int x;
        int y;
        int sum() { return x + y; }
    };
    namespace Shapes {
        struct Box {
            Geo::Point lo;
            Point hi;  // the enclosing namespace's type, unqualified
            int area() { return (hi.x - lo.x) * (hi.y - lo.y); }
        };
        typedef int Length;
    }
    Point make(int x, int y) { Point p; p.x = x; p.y = y; return p; }
}

Geo::Shapes::Box boxOf(Geo.Point lo, Geo::Point hi) {
    Geo.Shapes.Box b;
    b.lo = lo;
    b.hi = hi;
    return b;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Geo::Point a = Geo::make(1, 2);
    Geo.Point b = { 4, 7 };
    Geo::Shapes::Box box = boxOf(a, b);
    outputBuffer[0] = a.sum();
    outputBuffer[1] = b.sum();
    outputBuffer[2] = box.area();
    Geo::Shapes::Length len = Geo::Shapes::Length(9);
    outputBuffer[3] = len;
    Geo::Point arr[2] = { a, b };
    outputBuffer[4] = arr[1].x * 10 + arr[0].y;
    outputBuffer[5] = boxOf(Geo::make(0, 0), Geo::make(3, 5)).area();
}
