// A type stored in an interface-typed value must fit the interface's [anyValueSize(N)] (Slang's rule).
[anyValueSize(8)]
interface IShape { float area(); };
struct Box : IShape { float3 size; float area() { return size.x * size.y; } };

float measure(float3 s) {
    Box b;
    b.size = s;
    IShape shape = b;
    return shape.area();
}
