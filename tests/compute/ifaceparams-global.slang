// Interface-typed globals are specialization parameters (Slang's existential shader parameters): the test's
// globalSpecializationArg lines give their concrete types, in declaration order, and each is compiled as that
// type. Its data follows the ordinary globals (pending data), so gBias, declared after it, is laid out first.
//TEST_INPUT: globalSpecializationArg Rect
//TEST_INPUT: globalSpecializationArg Doubler
//TEST_INPUT:uniform(data=[3]):name=gShape.w
//TEST_INPUT:uniform(data=[4]):name=gShape.h
//TEST_INPUT:uniform(data=[100]):name=gBias
//TEST_INPUT:uniform(data=[7]):name=gOp.offset
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IShape {
    int area();
    int code();
}
struct Rect : IShape {
    int w;
    int h;
    int area() { return w * h; }
    int code() { return 1; }
}
struct Circle : IShape {
    int r;
    int area() { return 3 * r * r; }
    int code() { return 2; }
}

interface IOp {
    int apply(int x);
}
struct Doubler : IOp {
    int offset;
    int apply(int x) { return 2 * x + offset; }
}

IShape gShape;
uniform int gBias;
IOp gOp;

// A generic function called with the parameter: its T is the concrete type.
int describe<S : IShape>(S s) { return s.code() * 1000 + s.area(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = gShape.area() + gBias;
    outputBuffer[1] = gShape.code();
    outputBuffer[2] = gOp.apply(gShape.area());
    outputBuffer[3] = describe(gShape);
    outputBuffer[4] = gOp.apply(gBias);
}
