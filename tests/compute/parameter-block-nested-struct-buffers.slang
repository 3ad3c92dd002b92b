// Buffers inside a struct inside the block's struct: their slots are named by path ("io.input").
//TEST_INPUT: set gJob = new Job{ 2, new Io{ ubuffer(data=[9 8 7 6], stride=4), out ubuffer(data=[0 0 0 0], stride=4) } }
struct Io {
    StructuredBuffer<uint> input;
    RWStructuredBuffer<uint> output;
};
struct Job {
    uint shift;
    Io io;
};
ParameterBlock<Job> gJob;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    gJob.io.output[i] = gJob.io.input[i] << gJob.shift;
}
