// switch over an enum: cases of a scoped and of an unscoped enum, fall-through, default.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

enum class Shape { Circle, Square, Triangle, Hexagon };
enum Unit { Meter = 1, Foot = 3 };

int sides(Shape s) {
    switch (s) {
        case Shape::Circle: return 0;
        case Shape.Square: return 4;
        case Shape::Triangle: return 3;
        default: return 6;
    }
}

int toCm(Unit u) {
    int cm = 0;
    switch (u) {
        case Foot: cm += 30;  // falls through
        case Meter: cm += 100; break;
    }
    return cm;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = sides(Shape::Circle);
    outputBuffer[1] = sides(Shape::Square);
    outputBuffer[2] = sides(Shape(2));
    outputBuffer[3] = sides(Shape::Hexagon);
    outputBuffer[4] = toCm(Meter);
    outputBuffer[5] = toCm(Unit::Foot);
}
