// Globals of several modules: main imports a, which imports b. Every path that binds a program (the Session,
// facetc -target, -reflection-json) orders modules imports-first (b, a, main), so the emitted code and the
// reflection agree on which block takes which set.
import a;
import b;
RWStructuredBuffer<float> outputBuffer;
[numthreads(1,1,1)]
void computeMain() { outputBuffer[0] = gA.v.x + gB.v.x; }
