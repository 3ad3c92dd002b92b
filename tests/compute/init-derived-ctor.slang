// A derived struct's own constructors: the base part starts from the base's __init() (and the base's field
// defaults), then the body may assign inherited fields; a base method is callable in the body.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Shape {
    int sides = 3;
    int scale;
    __init() { scale = 2; }
    int perimeter() { return sides * scale; }
};

struct Square : Shape {
    int color;
    __init(int c) { sides = 4; color = c + perimeter(); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Square s = Square(1);
    outputBuffer[0] = s.sides;
    outputBuffer[1] = s.scale;
    outputBuffer[2] = s.color;
    Square t = { 5 };
    outputBuffer[3] = t.perimeter() + t.color;
}
