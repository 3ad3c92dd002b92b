// Static members: methods called through the type (`S.f()`, `S::f()`) and through a value, static const
// fields, a static mutable field shared by every value, and static methods calling each other unqualified.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Ids {
    static const int kBase = 100;
    static int issued = 0;
    int id;
    static int next() { issued += 1; return kBase + issued; }
    static Ids make() { Ids i; i.id = next(); return i; }
    static int twice(int x) { return x * 2; }
    int plusBase() { return id + kBase + twice(1); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Ids a = Ids.make();
    Ids b = Ids::make();
    outputBuffer[0] = a.id;
    outputBuffer[1] = b.id;
    outputBuffer[2] = Ids.issued;
    outputBuffer[3] = b.twice(21);
    outputBuffer[4] = a.plusBase();
    Ids::issued = 10;
    outputBuffer[5] = Ids.next() + Ids::kBase;
}
