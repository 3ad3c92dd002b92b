// `let` (immutable) and `var` locals, with and without types: the type comes from the initial value.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct P { int a; int b; };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    let k = 7;
    let half : float = 0.5;
    var count = 0;
    var scale : int = 3;
    var uninitialised : int;
    uninitialised = k * 2;
    for (var i = 0; i < k; i++) count += i;
    let v = float3(1.0, 2.0, 3.0);
    var w = v * half;
    P p0 = { 4, 5 };
    let p = p0;
    var q = p;
    q.a = 40;
    let u = 5u;
    var shifted = u << 3;
    outputBuffer[0] = count;
    outputBuffer[1] = scale * uninitialised;
    outputBuffer[2] = int(w.z * 10.0);
    outputBuffer[3] = p.a * 100 + q.a;
    outputBuffer[4] = int(shifted) - int(u);
    outputBuffer[5] = p.b;
}
