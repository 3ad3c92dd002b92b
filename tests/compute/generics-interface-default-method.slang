// Interface methods with a default body: used when the conforming type has none, replaced by an `override`
// (or a plain method) when it has one; a default body calls the type's other requirements through `this`.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IShape {
    int sides();
    int perimeter(int side) { return sides() * side; }
    int describe() { return 100 + this.sides(); }
};

struct Triangle : IShape {
    int sides() { return 3; }
};
struct Square : IShape {
    int sides() { return 4; }
    override int perimeter(int side) { return side * 4 + 1; }
};

int measure<S : IShape>(S s, int side) { return s.perimeter(side) * 1000 + s.describe(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Triangle t;
    Square q;
    outputBuffer[0] = measure(t, 5);
    outputBuffer[1] = measure(q, 5);
    outputBuffer[2] = t.perimeter(7);
    outputBuffer[3] = q.describe();
    outputBuffer[4] = q.perimeter(2);
}
