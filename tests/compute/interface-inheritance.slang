// An interface inheriting another: a type conforming to the derived one serves generic code bounded by either.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IShape {
    int area();
};
interface ISolid : IShape {
    int depth();
};
struct Brick : ISolid {
    int w, h, d;
    int area() { return w * h; }
    int depth() { return d; }
};

int areaOf<S : IShape>(S s) { return s.area(); }
int volumeOf<S : ISolid>(S s) { return s.area() * s.depth(); }
int viaBase<S : ISolid>(S s) { return areaOf(s) + 1; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Brick b = { 2, 3, 4 };
    outputBuffer[0] = areaOf(b);
    outputBuffer[1] = volumeOf(b);
    outputBuffer[2] = viaBase(b);
}
