// Dotted imports (`import toy.vec_ops;` is toy/vec-ops.slang), string imports with and without .slang, one
// module reached by three spellings, an import found in the importing file's folder, `__exported import`.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
import toy.vec_ops;
import "toy/plain_file.slang";
import "toy/plain_file";
import toy_all;

RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Pair p = { 2, 3 };
    Pair q = { 4, 5 };
    outputBuffer[0] = dotPair(p, q);
    outputBuffer[1] = plainValue(7);
    outputBuffer[2] = tagValue(makeTag(9));
    outputBuffer[3] = exported(5);
}
