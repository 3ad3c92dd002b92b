// Several generic parameters with `where` clauses, and a generic function calling another generic function.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IWeight {
    int weight();
};
struct Light : IWeight { int weight() { return 2; } };
struct Heavy : IWeight { int w; int weight() { return w; } };

int total<A, B>(A a, B b) where A : IWeight where B : IWeight { return a.weight() + b.weight(); }

int scaledTotal<A : IWeight, B : IWeight>(A a, B b, int scale) { return total(a, b) * scale; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Light l;
    Heavy h = { 40 };
    outputBuffer[0] = total(l, h);
    outputBuffer[1] = total<Heavy, Heavy>(h, h);
    outputBuffer[2] = scaledTotal(h, l, 3);
}
