// fmod's result has the sign of the dividend (x - y * trunc(x / y)), unlike GLSL's mod.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = fmod(5.5, 2.0);
    outputBuffer[1] = fmod(-5.5, 2.0);
    outputBuffer[2] = fmod(5.5, -2.0);
    float2 v = fmod(float2(7.25, -0.75), float2(1.0, 0.5));
    outputBuffer[3] = v.x + v.y;
}
