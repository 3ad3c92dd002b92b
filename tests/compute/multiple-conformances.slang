// One struct conforming to two interfaces, passed to functions bounded by each and by both.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface INamed { int id(); };
interface ISized { int size(); };
struct File : INamed, ISized {
    int n, bytes;
    int id() { return n; }
    int size() { return bytes; }
};

int idOf<T : INamed>(T t) { return t.id(); }
int sizeOf<T : ISized>(T t) { return t.size(); }
int both<T>(T t) where T : INamed where T : ISized { return t.id() * 1000 + t.size(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    File f = { 7, 512 };
    outputBuffer[0] = idOf(f);
    outputBuffer[1] = sizeOf(f);
    outputBuffer[2] = both(f);
}
