// The autodiff attributes and modifiers change nothing for code that is never differentiated: [Differentiable],
// [BackwardDifferentiable], [ForwardDifferentiable], no_diff parameters, detach(x), IDifferentiable structs.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Sample : IDifferentiable {
    float value;
    float weight;
};

[Differentiable]
float scaled(float x, no_diff float k) { return detach(x) * k; }

[BackwardDifferentiable]
float square(float x) { return x * x; }

[ForwardDifferentiable]
float3 twice(float3 v) { return detach(v) + v; }

[Differentiable]
float weighted(Sample s) { return s.value * detach(s.weight); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = int(scaled(2.5, 4.0));
    outputBuffer[1] = int(square(-6.0));
    outputBuffer[2] = int(twice(float3(1, 2, 3)).z);
    Sample s;
    s.value = 3.0;
    s.weight = 0.5;
    outputBuffer[3] = int(weighted(s) * 10);
    outputBuffer[4] = int(detach(7));
    outputBuffer[5] = int(scaled(detach(1.5), 2.0));
    outputBuffer[6] = int(detach(float2(8, 9)).y);
    outputBuffer[7] = 1;
}
