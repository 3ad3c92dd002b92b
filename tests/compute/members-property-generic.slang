// Properties of a generic struct and of an extension.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Pair<T> {
    T a;
    T b;
    property T first { get { return a; } set { a = newValue; } }
};

struct Cell { int v; };
extension Cell {
    property int tripled { get { return v * 3; } set { v = newValue / 3; } }
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Pair<int> p;
    p.a = 4;
    p.b = 9;
    p.first = p.first + 10;
    outputBuffer[0] = p.a;
    Pair<float> q;
    q.a = 1.5;
    q.b = 0.0;
    q.first = q.first * 4.0;
    outputBuffer[1] = int(q.a);
    Cell c;
    c.v = 5;
    c.tripled = 27;
    outputBuffer[2] = c.v;
    outputBuffer[3] = c.tripled;
}
