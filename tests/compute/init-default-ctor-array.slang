// An array of structs with a no-argument __init: each element is initialized by it, also the elements a
// partial initializer list leaves out.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Cell {
    int v;
    __init() { v = 7; }
    __init(int x) { v = x; }
};

struct Plain {
    int a = 4;
    int b;
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Cell cells[3];
    cells[1].v = 1;
    outputBuffer[0] = cells[0].v + cells[1].v * 10 + cells[2].v * 100;
    Cell some[3] = { Cell(2) };
    outputBuffer[1] = some[0].v + some[1].v * 10 + some[2].v * 100;
    Plain plains[2];
    outputBuffer[2] = plains[0].a + plains[1].a * 10;
    Plain listed[3] = { { 1, 2 }, { 3 } };
    outputBuffer[3] = listed[0].a * 100 + listed[0].b * 10 + listed[1].a;
    outputBuffer[4] = listed[1].b * 100 + listed[2].a * 10 + listed[2].b;
    Cell grid[2][2];
    outputBuffer[5] = grid[0][0].v + grid[1][1].v;
}
