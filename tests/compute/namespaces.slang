// Namespaces: functions and structs inside, nested namespaces, `::` and `.` qualification, reopening one.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

namespace geometry {
    struct Size { int w; int h; };
    int area(Size s) { return s.w * s.h; }
    namespace detail {
        int twice(int v) { return 2 * v; }
    }
}

namespace geometry {
    int perimeter(Size s) { return detail::twice(s.w + s.h); }
}

int area(int side) { return side * side; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    geometry::Size s = { 3, 5 };
    outputBuffer[0] = geometry::area(s);
    outputBuffer[1] = geometry.perimeter(s);
    outputBuffer[2] = geometry::detail::twice(21);
    outputBuffer[3] = area(6);
}
