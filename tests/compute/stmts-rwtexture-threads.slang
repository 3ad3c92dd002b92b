// Each of 16 threads writes and reads back its own texel of a 4x4 storage image, addressed by its
// SV_GroupThreadID, with `[]` on uint2 and int2 coordinates and Load.
//TEST_INPUT: RWTexture2D(format=R32Uint, size=4, content=one):name=grid
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWTexture2D<uint> grid;
RWStructuredBuffer<uint> outputBuffer;

[numthreads(4, 4, 1)]
void computeMain(uint3 local : SV_GroupThreadID, uint index : SV_GroupIndex) {
    uint before = grid[local.xy];
    grid[local.xy] = local.x * 10 + local.y;
    grid[int2(local.xy)] += before;
    outputBuffer[index] = grid.Load(int2(local.xy)) * 100 + before;
}
