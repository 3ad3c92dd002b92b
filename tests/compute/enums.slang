// Enums: implicit and explicit values, `enum class` with an underlying type, switch on cases, int conversion.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

enum Shape { Circle, Square, Triangle = 5, Hexagon };

enum class Mode : uint {
    Off = 0,
    Low = 10,
    High = 20,
};

int corners(Shape s) {
    switch (s) {
    case Circle: return 0;
    case Square: return 4;
    case Triangle: return 3;
    default: return 6;
    }
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = int(Square);
    outputBuffer[1] = int(Hexagon);
    outputBuffer[2] = corners(Shape::Triangle) + corners(Hexagon) * 10;
    Mode m = Mode::High;
    outputBuffer[3] = int(m);
    outputBuffer[4] = m == Mode::Low ? 1 : 2;
    Shape fromInt = (Shape)1;
    outputBuffer[5] = corners(fromInt);
}
