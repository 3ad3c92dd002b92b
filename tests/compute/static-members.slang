// Static methods and static const fields, reached through the type with `.` and `::`.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Grid {
    static const int kWidth = 8;
    static const int kHeight = 4;
    int cells;
    static int indexOf(int x, int y) { return y * kWidth + x; }
    static Grid make() {
        Grid g;
        g.cells = kWidth * kHeight;
        return g;
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = Grid.indexOf(3, 2);
    outputBuffer[1] = Grid::indexOf(7, 3);
    outputBuffer[2] = Grid.make().cells;
    outputBuffer[3] = Grid::kWidth - Grid.kHeight;
}
