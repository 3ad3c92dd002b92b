// Dynamic dispatch (Slang's user guide, "Interface-typed Values"): the concrete type of an interface-typed value
// is chosen at run time, from buffer data, among three conformances of different sizes; the value is then
// passed, returned and called through its interface, in a loop over the inputs.
//TEST_INPUT:ubuffer(data=[0 1 2 1 0 2 2 0], stride=4):name=kinds
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> kinds;
RWStructuredBuffer<int> outputBuffer;

interface IShape {
    float area();
    int corners();
};

struct Circle : IShape {
    float radius;
    float area() { return 3.0 * radius * radius; }
    int corners() { return 0; }
};

struct Rect : IShape {
    float2 size;
    float area() { return size.x * size.y; }
    int corners() { return 4; }
};

struct Tri : IShape {
    float base;
    float height;
    uint tag;
    float area() { return 0.5 * base * height; }
    int corners() { return 3 + int(tag); }
};

IShape makeShape(int kind, float v) {
    if (kind == 0) {
        Circle c;
        c.radius = v;
        return c;
    } else if (kind == 1) {
        Rect r;
        r.size = float2(v, v + 1.0);
        return r;
    }
    Tri t;
    t.base = v;
    t.height = 4.0;
    t.tag = 10;
    return t;
}

int describe(IShape s) { return int(s.area() * 4.0) * 100 + s.corners(); }

[numthreads(8, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = int(dispatchThreadID.x);
    IShape s = makeShape(kinds[i], float(i + 1));
    IShape t;
    if (kinds[(i + 1) % 8] == 2)
        t = s;
    else
        t = makeShape(kinds[(i + 1) % 8], 2.0);
    outputBuffer[i] = describe(s) * 1000 + t.corners();
}
