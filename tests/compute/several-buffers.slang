// Four buffers at once, declared in an order that is not the order of the directives.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=sums
//TEST_INPUT:ubuffer(data=[1 2 3 4], stride=4):name=a
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=products
//TEST_INPUT:ubuffer(data=[10 20 30 40], stride=4):name=b
StructuredBuffer<int> a;
RWStructuredBuffer<int> products;
StructuredBuffer<int> b;
RWStructuredBuffer<int> sums;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    sums[i] = a[i] + b[i];
    products[i] = a[i] * b[3 - i];
}
