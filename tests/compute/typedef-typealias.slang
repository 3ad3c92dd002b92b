// typedef and typealias for builtin types, structs, arrays and generic structs, used as local and field types.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

typedef int Count;
typealias Coord = int2;
typedef int Triple[3];

struct Pair<T> { T first; T second; };
typealias IntPair = Pair<int>;
typedef Pair<Coord> CoordPair;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Count n = 4;
    Coord c = Coord(2, 3);
    Triple t = { 5, 6, 7 };
    IntPair p = { 8, 9 };
    CoordPair cp;
    cp.first = c;
    cp.second = c * n;
    outputBuffer[0] = n + c.x * c.y;
    outputBuffer[1] = t[0] + t[2];
    outputBuffer[2] = p.first * p.second;
    outputBuffer[3] = cp.second.y - cp.first.x;
}
