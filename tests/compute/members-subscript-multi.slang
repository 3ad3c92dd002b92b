// Subscripts with two indices (`g[x, y]`) and with none (`g[]`), beside a one-index one on the same type.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Grid {
    int cells[12];
    int cursor;
    __subscript(int x, int y) -> int {
        get { return cells[y * 3 + x]; }
        set { cells[y * 3 + x] = newValue; }
    }
    __subscript(int i) -> int {
        get { return cells[i]; }
    }
    __subscript() -> int {
        get { return cells[cursor]; }
        set { cells[cursor] = newValue; }
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Grid g;
    for (int i = 0; i < 12; i++) g.cells[i] = 0;
    g.cursor = 7;
    g[1, 2] = 5;          // cell 7
    g[2, 3] = g[1, 2] + 1; // cell 11 = 6
    outputBuffer[0] = g[7];
    outputBuffer[1] = g[11];
    outputBuffer[2] = g[];
    g[] = 40;
    outputBuffer[3] = g[1, 2];
    g.cursor = 0;
    g[] = g[2, 3] * 2;
    outputBuffer[4] = g[0];
    outputBuffer[5] = g[(1, 0)];  // a parenthesised comma is one index
}
