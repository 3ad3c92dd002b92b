// A constructor starts from the field defaults: what its body does not assign keeps its default value.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Settings {
    int width = 640;
    int height = 480;
    float scale = 0.5;
    int frames;
    __init(int w) { width = w; frames = width / 10; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Settings s = Settings(800);
    outputBuffer[0] = s.width;
    outputBuffer[1] = s.height;
    outputBuffer[2] = int(s.scale * 4.0);
    outputBuffer[3] = s.frames;
    Settings t = Settings(100);
    outputBuffer[4] = t.height + t.frames;
}
