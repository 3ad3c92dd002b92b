// A `static` global of a struct type with field defaults starts with them.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Limits { int lo = -2; int hi = 9; float mid; };
struct Holder { Limits limits; int count = 5; };

static Limits gLimits;
static Holder gHolder;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = gLimits.lo;
    gLimits.hi += 1;
    outputBuffer[1] = gLimits.hi + int(gLimits.mid);
    outputBuffer[2] = gHolder.limits.hi * 10 + gHolder.count;
}
