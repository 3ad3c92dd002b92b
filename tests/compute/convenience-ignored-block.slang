// `__ignored_block { ... }` is skipped whole (nested braces balanced, its text never checked);
// `__transparent_block { ... }` and `__file_decl { ... }` add their members to the enclosing scope.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

__ignored_block
{
    this is not { a declaration { at all } } and names nothing: undeclaredThing(1, 2);
    int helper() { return 1000; }
}

__transparent_block
{
    int helper() { return 7; }
    static const int kBase = 30;
    struct Pair { int a; int b; };
}

__file_decl
{
    int fileLocal(int x) { return x * 3; }
}

struct Holder
{
    int v;
    __transparent_block
    {
        int twice() { return v * 2; }
    }
    __ignored_block { int twice() { return 0; } }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = helper();
    outputBuffer[1] = kBase + 1;
    Pair p = { 4, 5 };
    outputBuffer[2] = p.a * 10 + p.b;
    outputBuffer[3] = fileLocal(14);
    Holder h;
    h.v = 21;
    outputBuffer[4] = h.twice();
    outputBuffer[5] = fileLocal(helper());
}
